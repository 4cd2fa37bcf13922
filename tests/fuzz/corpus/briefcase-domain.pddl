; Briefcase world: moving the briefcase moves everything inside it (conditional effects).
(define (domain briefcase)
  (:requirements :strips :typing :equality :negative-preconditions :conditional-effects)
  (:types location portable)
  (:predicates (at-briefcase ?l - location) (at ?o - portable ?l - location) (in ?o - portable))

  (:action move-briefcase
    :parameters (?from ?to - location)
    :precondition (and (at-briefcase ?from) (not (= ?from ?to)))
    :effect (and (at-briefcase ?to) (not (at-briefcase ?from))
                 (forall (?o - portable)
                   (when (in ?o) (and (at ?o ?to) (not (at ?o ?from)))))))

  (:action put-in
    :parameters (?o - portable ?l - location)
    :precondition (and (at ?o ?l) (at-briefcase ?l) (not (in ?o)))
    :effect (in ?o))

  (:action take-out
    :parameters (?o - portable)
    :precondition (in ?o)
    :effect (not (in ?o))))
