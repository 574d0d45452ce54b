x, y = t1
