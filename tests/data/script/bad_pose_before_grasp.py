bbox = rw.detect_object("blue block")
rw.pick_up_object(grasp_pose)
grasp_pose = rw.get_grasp_pose("blue block", bbox)
rw.place_object(basket)
