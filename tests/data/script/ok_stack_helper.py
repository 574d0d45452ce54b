# The same plan through a helper function and a list of moves.
BLOCK = 0.05

def move(label, section, level):
    bbox = rw.detect_object(label)
    pose = rw.get_grasp_pose(label, bbox)
    rw.pick_up_object(pose)
    target = section.copy()
    target[2] += level * BLOCK
    rw.place_object(target)

moves = [("blue", t1, 0), ("red", t6, 0), ("green", t6, 1), ("blue", t6, 2)]
for label, section, level in moves:
    move(label, section, level)
print(f"moved {len(moves)} blocks")
