bbox = rw.detect_object()
