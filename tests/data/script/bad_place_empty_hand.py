rw.place_object(t1)
