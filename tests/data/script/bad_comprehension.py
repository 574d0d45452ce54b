poses = [p for p in [t1, t2]]
