# Fig. 7 style: X, Y, Z in alphabetical order from left to right (on blue, red, green).
bbox = rw.detect_object("block Y")
grasp_pose = rw.get_grasp_pose("block Y", bbox)
rw.pick_up_object(grasp_pose)
rw.place_object(t1)

bbox = rw.detect_object("block X")
grasp_pose = rw.get_grasp_pose("block X", bbox)
rw.pick_up_object(grasp_pose)
place_pose = t4.copy()
place_pose[2] += 0.05
rw.place_object(place_pose)

bbox = rw.detect_object("block Z")
grasp_pose = rw.get_grasp_pose("block Z", bbox)
rw.pick_up_object(grasp_pose)
place_pose = t6.copy()
place_pose[2] += 0.05
rw.place_object(place_pose)

bbox = rw.detect_object("block Y")
grasp_pose = rw.get_grasp_pose("block Y", bbox)
rw.pick_up_object(grasp_pose)
place_pose = t5.copy()
place_pose[2] += 0.05
rw.place_object(place_pose)
