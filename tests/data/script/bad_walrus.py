if (n := 3) > 2:
    pass
