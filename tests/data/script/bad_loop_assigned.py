for label in ["blue block"]:
    bbox = rw.detect_object(label)
    pose = rw.get_grasp_pose(label, bbox)
rw.pick_up_object(pose)
