# Fig. 5 style: pick the block closest to the basket and put it into the basket.
blue_bbox = rw.detect_object("blue block")
grasp_pose = rw.get_grasp_pose("blue block", blue_bbox)
rw.pick_up_object(grasp_pose)
place_pose = basket.copy()
place_pose[2] += 0.02
rw.place_object(place_pose)
