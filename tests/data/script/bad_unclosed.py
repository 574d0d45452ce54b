pose = rw.get_grasp_pose("blue block", bbox
