; Stacks with derived predicates: above is the transitive closure of on (stratum 0), and a block is
; buried when something is above it and it is not the bottom of a clear tower (negation: stratum 1).
(define (domain towers)
  (:requirements :adl :derived-predicates)
  (:types block)
  (:predicates (on ?x ?y - block) (ontable ?x - block) (clear ?x - block) (above ?x ?y - block)
               (covered ?x - block) (free ?x - block))
  (:derived (above ?x ?y - block) (or (on ?x ?y) (exists (?z - block) (and (on ?x ?z) (above ?z ?y)))))
  (:derived (covered ?x - block) (exists (?y - block) (above ?y ?x)))
  (:derived (free ?x - block) (not (covered ?x)))
  (:action move-to-table
    :parameters (?x ?y - block)
    :precondition (and (on ?x ?y) (free ?x))
    :effect (and (not (on ?x ?y)) (ontable ?x) (clear ?y)))
  (:action move-onto
    :parameters (?x ?y - block)
    :precondition (and (ontable ?x) (free ?x) (free ?y) (not (= ?x ?y)))
    :effect (and (not (ontable ?x)) (on ?x ?y) (not (clear ?y)))))
