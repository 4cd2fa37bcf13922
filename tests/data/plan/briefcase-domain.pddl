; The briefcase world: moving the briefcase moves every object inside it (conditional effects).
(define (domain briefcase)
  (:requirements :adl)
  (:types location portable)
  (:predicates (at-bc ?l - location) (at ?o - portable ?l - location) (in ?o - portable))
  (:action move
    :parameters (?from ?to - location)
    :precondition (and (at-bc ?from) (not (= ?from ?to)))
    :effect (and (at-bc ?to) (not (at-bc ?from))
                 (forall (?o - portable) (when (in ?o) (and (at ?o ?to) (not (at ?o ?from)))))))
  (:action put-in
    :parameters (?o - portable ?l - location)
    :precondition (and (at ?o ?l) (at-bc ?l) (not (in ?o)))
    :effect (in ?o))
  (:action take-out
    :parameters (?o - portable)
    :precondition (in ?o)
    :effect (not (in ?o))))
