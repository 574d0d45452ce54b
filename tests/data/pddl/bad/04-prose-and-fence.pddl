Sure! Here's the problem file:

```pddl
(define (problem rearrange)
  (:domain blocksworld)
  (:objects
    blue red green x y z - block
    t1 t2 t3 t4 t5 t6 basket - table)
  (:init
    (arm-empty)
    (on-table blue t4) (on-table red t5) (on-table green t6)
    (on y blue) (on z red) (on x green)
    (clear x) (clear y) (clear z)
    (clear-table t1) (clear-table t2) (clear-table t3) (clear-table basket))
  (:goal (and (on x blue) (on y red) (on z green))))
```

Let me know if you need any changes.
