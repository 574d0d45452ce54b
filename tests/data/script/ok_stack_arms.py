# Both arms, named explicitly.
bbox = rw.detect_object("blue")
rw.pick_up_object(rw.get_grasp_pose("blue", bbox), arm="left")
bbox = rw.detect_object("red")
pose = rw.get_grasp_pose("red", bbox)
rw.place_object(t1, arm="left")
rw.pick_up_object(pose, arm="right")
rw.place_object(t6, arm="right")
bbox = rw.detect_object("green")
rw.pick_up_object(rw.get_grasp_pose("green", bbox), arm="right")
above = t6.copy()
above[2] = above[2] + 0.05
rw.place_object(above, arm="right")
bbox = rw.detect_object("blue")
rw.pick_up_object(rw.get_grasp_pose("blue", bbox), arm="left")
above[2] += 0.05
rw.place_object(above, arm="left")
