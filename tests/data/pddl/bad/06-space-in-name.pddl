(define (problem pickplace)
  (:domain blocksworld)
  (:objects
    red_block green_block blue_block - block
    t1 t2 t3 t4 t5 t6 basket - table)
  (:init
    (arm-empty)
    (on-table red_block t4)
    (on-table green_block t5)
    (on-table blue block t6)
    (clear red_block) (clear green_block) (clear blue_block)
    (clear-table t1) (clear-table t2) (clear-table t3) (clear-table basket))
  (:goal (on-table blue_block basket)))
