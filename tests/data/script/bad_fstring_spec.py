print(f"{t1[2]:.3f}")
