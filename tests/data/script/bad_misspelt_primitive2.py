bbox = rw.detect("blue block")
