# The place pose computed from the basket's pose, lifted by half a block and dropped.
bbox = rw.detect_object("blue_block")
pose = rw.get_grasp_pose("blue_block", bbox)
rw.pick_up_object(pose)
drop = basket[:]
drop[2] += 0.08
rw.place_object(drop)
