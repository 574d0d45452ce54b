print("level " + 2)
