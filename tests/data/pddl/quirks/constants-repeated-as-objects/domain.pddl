; The domain declares a constant that its problems declare again as an object (IPC generators do this).
(define (domain constants-and-objects)
  (:requirements :strips :typing)
  (:types robot room)
  (:constants home - room)
  (:predicates (in ?r - robot ?x - room) (door ?x ?y - room))
  (:action go
    :parameters (?r - robot ?x ?y - room)
    :precondition (and (in ?r ?x) (door ?x ?y))
    :effect (and (not (in ?r ?x)) (in ?r ?y))))
