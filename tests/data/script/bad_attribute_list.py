pose = t1.pop()
