# Stack red at the bottom, green in the middle, blue on top, on t6.
bbox = rw.detect_object("blue block")
grasp_pose = rw.get_grasp_pose("blue block", bbox)
rw.pick_up_object(grasp_pose)
rw.place_object(t1)

bbox = rw.detect_object("red block")
grasp_pose = rw.get_grasp_pose("red block", bbox)
rw.pick_up_object(grasp_pose)
rw.place_object(t6)
