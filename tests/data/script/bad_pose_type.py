bbox = rw.detect_object("blue block")
rw.pick_up_object("blue block")
