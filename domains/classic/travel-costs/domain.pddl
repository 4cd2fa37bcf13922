; Travel between cities with action costs: driving costs the road's length, flying between two
; airports costs a flat 3.
(define (domain travel-costs)
  (:requirements :strips :typing :action-costs)
  (:types city)
  (:predicates (at ?c - city) (road ?from ?to - city) (airport ?c - city))
  (:functions (total-cost) - number (road-length ?from ?to - city) - number)

  (:action drive
    :parameters (?from ?to - city)
    :precondition (and (at ?from) (road ?from ?to))
    :effect (and (at ?to) (not (at ?from)) (increase (total-cost) (road-length ?from ?to))))

  (:action fly
    :parameters (?from ?to - city)
    :precondition (and (at ?from) (airport ?from) (airport ?to))
    :effect (and (at ?to) (not (at ?from)) (increase (total-cost) 3))))
