(define (domain lonely)
  (:requirements :strips)
  (:predicates (done))
  (:action do :effect (done)))
