; Driving between cities with road lengths as action costs.
(define (domain roads)
  (:requirements :strips :typing :action-costs)
  (:types city)
  (:predicates (at ?c - city) (road ?from ?to - city))
  (:functions (total-cost) - number (length ?from ?to - city) - number)
  (:action drive
    :parameters (?from ?to - city)
    :precondition (and (at ?from) (road ?from ?to))
    :effect (and (not (at ?from)) (at ?to) (increase (total-cost) (length ?from ?to))))
  (:action honk
    :parameters (?c - city)
    :precondition (at ?c)
    :effect (increase (total-cost) 1)))
