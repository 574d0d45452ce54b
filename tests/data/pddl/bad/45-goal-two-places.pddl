; the goal puts green both on red and on section t6 (misread order).
(define (problem stack)
  (:domain blocksworld)
  (:objects
    red green blue - block
    t1 t2 t3 t4 t5 t6 basket - table)
  (:init
    (arm-empty)
    (on-table green t2) (on red green) (on blue red)
    (clear blue)
    (clear-table t1) (clear-table t3) (clear-table t4) (clear-table t5) (clear-table t6)
    (clear-table basket))
  (:goal (and (on-table red t6) (on green red) (on-table green t6) (on blue green))))
