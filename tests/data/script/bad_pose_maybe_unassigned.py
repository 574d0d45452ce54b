bbox = rw.detect_object("blue block")
if len("blue") > 3:
    grasp_pose = rw.get_grasp_pose("blue block", bbox)
rw.pick_up_object(grasp_pose)
rw.place_object(basket)
