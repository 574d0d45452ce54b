(define (problem stack-numbered)
  (:domain blocksworld)
  (:objects
    1 2 3 - block
    t1 t2 t3 t4 t5 t6 basket - table)
  (:init
    (arm-empty)
    (on-table 1 t1) (on-table 2 t2) (on-table 3 t3)
    (clear 1) (clear 2) (clear 3)
    (clear-table t4) (clear-table t5) (clear-table t6) (clear-table basket))
  (:goal (and (on-table 1 t6) (on 2 1) (on 3 2))))
