# Rearrangement with a dict of targets and a while loop.
order = ["y", "x", "z", "y"]
targets = {"x": t4, "y": t5, "z": t6}
moved = {}
i = 0
while i < len(order):
    name = order[i]
    bbox = rw.detect_object(name)
    pose = rw.get_grasp_pose(name, bbox)
    rw.pick_up_object(pose)
    if name == "y" and "y" not in moved:
        rw.place_object(t1)
        moved["y"] = True
    else:
        p = targets[name].copy()
        p[2] += 0.05
        rw.place_object(p)
    i += 1
