targets = {"x": t4}
p = targets["y"]
