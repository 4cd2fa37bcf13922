; Towers of blocks with derived predicates: (covered ?x) holds when something is on ?x, and
; (above ?x ?y) is the recursive closure of on. Moves need (not (covered ...)): a negated derived
; predicate in a precondition. Moving a block also lifts it off whatever it was on (forall/when).
(define (domain towers-derived)
  (:requirements :strips :typing :equality :negative-preconditions :disjunctive-preconditions
                 :existential-preconditions
                 :conditional-effects :derived-predicates)
  (:types block)
  (:predicates (on ?x ?y - block) (ontable ?x - block) (covered ?x - block) (above ?x ?y - block))

  (:derived (covered ?x - block) (exists (?y - block) (on ?y ?x)))
  (:derived (above ?x ?y - block)
    (or (on ?x ?y) (exists (?z - block) (and (on ?x ?z) (above ?z ?y)))))

  (:action move-onto
    :parameters (?x ?y - block)
    :precondition (and (not (= ?x ?y)) (not (covered ?x)) (not (covered ?y)))
    :effect (and (on ?x ?y) (not (ontable ?x))
                 (forall (?z - block) (when (on ?x ?z) (not (on ?x ?z))))))

  (:action move-to-table
    :parameters (?x - block)
    :precondition (and (not (covered ?x)) (not (ontable ?x)))
    :effect (and (ontable ?x)
                 (forall (?z - block) (when (on ?x ?z) (not (on ?x ?z)))))))
