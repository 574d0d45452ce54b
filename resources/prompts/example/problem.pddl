(define (problem example)
  (:domain blocksworld)
  (:objects
    yellow orange purple - block
    t1 t2 t3 t4 t5 t6 basket - table)
  (:init
    (arm-empty)
    (on-table yellow t1) (on orange yellow) (on-table purple t5)
    (clear orange) (clear purple)
    (clear-table t2) (clear-table t3) (clear-table t4) (clear-table t6) (clear-table basket))
  (:goal (on yellow purple)))
