levels = 0
step = 0.05 / levels
