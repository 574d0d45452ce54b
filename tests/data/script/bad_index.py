pose = t1.copy()
pose[7] += 0.05
