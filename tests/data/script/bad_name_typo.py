bbox = rw.detect_object("blue block")
grasp_pose = rw.get_grasp_pose("blue block", bbox)
rw.pick_up_object(grasp_pos)
