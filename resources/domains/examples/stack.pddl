; The paper's stacking demonstration: blue on red on green at the centre section (t2);
; "stack red at the bottom, green in the middle, blue on top, on the right side" (t6).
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
  (:goal (and (on-table red t6) (on green red) (on blue green))))
