bbox = rw.detect_object("blue block")
pose = rw.get_grasp_pose("blue block", bbox)
rw.pick_up_object(pose, arm="middle")
