def move(label, target):
    pass
move("red")
