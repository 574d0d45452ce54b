# Stack red at the bottom, green in the middle, blue on top, on t6.
bbox = rw.detect_object("blue block")
grasp_pose = rw.get_grasp_pose("blue block", bbox)
rw.pick_up_object(grasp_pose)
rw.place_object(t1)

bbox = rw.detect_object("red block")
grasp_pose = rw.get_grasp_pose("red block", bbox)
rw.pick_up_object(grasp_pose)
rw.place_object(t6)

bbox = rw.detect_object("green block")
grasp_pose = rw.get_grasp_pose("green block", bbox)
rw.pick_up_object(grasp_pose)
place_pose = t6.copy()
place_pose[2] += 0.05
rw.place_object(place_pose)

bbox = rw.detect_object("blue block")
grasp_pose = rw.get_grasp_pose("blue block", bbox)
rw.pick_up_object(grasp_pose)
place_pose = t6.copy()
place_pose[2] += 0.10
rw.place_object(place_pose)
