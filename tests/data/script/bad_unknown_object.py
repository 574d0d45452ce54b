bbox = rw.detect_object("purple block")
