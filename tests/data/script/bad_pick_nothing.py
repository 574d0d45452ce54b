rw.pick_up_object(t3)
