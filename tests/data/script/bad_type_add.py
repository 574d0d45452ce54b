pose = t1 + 0.05
