; t5 is declared free while green stands on it.
(define (problem pickplace)
  (:domain blocksworld)
  (:objects
    red green blue - block
    t1 t2 t3 t4 t5 t6 basket - table)
  (:init
    (arm-empty)
    (on-table red t4) (on-table green t5) (on-table blue t6)
    (clear red) (clear green) (clear blue)
    (clear-table t1) (clear-table t2) (clear-table t3) (clear-table t5) (clear-table basket))
  (:goal (on-table blue basket)))
