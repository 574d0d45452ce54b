; The blocks-world domain of Kwon & Kim, "Neuro-Symbolic Task Replanning using Large
; Language Models" (2024): blocks stand on table sections (t1 ... t6) or on each other;
; the basket is a table object too. One arm's view: the two-arm schedule is derived from
; the plan's partial order (core/planner), not encoded here.
(define (domain blocksworld)
  (:requirements :strips :typing)
  (:types block table)
  (:predicates
    (on ?x - block ?y - block)          ; ?x stands directly on ?y
    (on-table ?x - block ?t - table)    ; ?x stands directly on section (or basket) ?t
    (clear ?x - block)                  ; nothing stands on ?x
    (clear-table ?t - table)            ; nothing stands on section ?t
    (holding ?x - block)
    (arm-empty))

  (:action pickup
    :parameters (?x - block ?t - table)
    :precondition (and (clear ?x) (on-table ?x ?t) (arm-empty))
    :effect (and (holding ?x) (clear-table ?t)
                 (not (clear ?x)) (not (on-table ?x ?t)) (not (arm-empty))))

  (:action putdown
    :parameters (?x - block ?t - table)
    :precondition (and (holding ?x) (clear-table ?t))
    :effect (and (on-table ?x ?t) (clear ?x) (arm-empty)
                 (not (holding ?x)) (not (clear-table ?t))))

  (:action stack
    :parameters (?x - block ?y - block)
    :precondition (and (holding ?x) (clear ?y))
    :effect (and (on ?x ?y) (clear ?x) (arm-empty)
                 (not (holding ?x)) (not (clear ?y))))

  (:action unstack
    :parameters (?x - block ?y - block)
    :precondition (and (on ?x ?y) (clear ?x) (arm-empty))
    :effect (and (holding ?x) (clear ?y)
                 (not (on ?x ?y)) (not (clear ?x)) (not (arm-empty)))))
