bbox = rw.detect_object("red block")
pose = rw.get_grasp_pose("red block", bbox)
rw.pick_up_object(pose)
