0; Hand-written fuzz seed: what the benchmark seeds lack (action costs, functions,
; constants, either types, equality, negative preconditions, a one-literal effect).
(define (domain Transport-Costs)
  (:requirements :strips :typing :equality :negative-preconditions :action-costs)
  (:types truck package - locatable location locatable - object city)
  (:constants depot-a - location hub - (either location city))
  (:predicates (at ?x - locatable ?l - location) (in ?p - package ?t - truck)
               (road ?a ?b - location) (closed ?l - location) (ready))
  (:functions (total-cost) - number (road-length ?a ?b - location) - number)
  (:action DRIVE
    :parameters (?t - truck ?from ?to - location)
    :precondition (and (at ?t ?from) (road ?from ?to) (not (= ?from ?to)) (not (closed ?to)))
    :effect (and (not (at ?t ?from)) (at ?t ?to) (increase (total-cost) (road-length ?from ?to))))
  (:action load
    :parameters (?p - package ?t - truck ?l - location)
    :precondition (and (at ?p ?l) (at ?t ?l))
    :effect (and (in ?p ?t) (not (at ?p ?l)) (increase (total-cost) 1)))
  (:action open-depot
    :parameters ()
    :precondition (= depot-a depot-a)
    :effect (ready)))
