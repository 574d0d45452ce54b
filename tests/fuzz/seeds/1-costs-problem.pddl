1; Hand-written fuzz seed: a problem with :init values, an equality goal and a metric.
(define (problem Deliver-1)
  (:domain transport-costs)
  (:requirements :typing :action-costs)
  (:objects t1 - truck p1 p2 - package l1 l2 - location)
  (:init (at t1 l1) (at p1 l1) (road l1 l2) (road l2 l1)
         (= (road-length l1 l2) 7) (= (road-length l2 l1) 7) (= (total-cost) 0))
  (:goal (and (at p1 l2) (not (at p2 l1)) (not (= l1 l2))))
  (:metric minimize (total-cost)))
