print(rw.__class__)
