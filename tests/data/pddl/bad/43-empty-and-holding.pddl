; the arm is declared empty while it holds blue.
(define (problem pickplace)
  (:domain blocksworld)
  (:objects
    red green blue - block
    t1 t2 t3 t4 t5 t6 basket - table)
  (:init
    (arm-empty) (holding blue)
    (on-table red t4) (on-table green t5)
    (clear red) (clear green)
    (clear-table t1) (clear-table t2) (clear-table t3) (clear-table t6) (clear-table basket))
  (:goal (on-table blue basket)))
