rw.move_arm_home()
