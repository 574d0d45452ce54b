bbox = rw.detect_object("blue block")
rw.pick_up_object(rw.get_grasp_pose("blue block", bbox))
away = t1.copy()
away[0] += 0.1
rw.place_object(away)
