(define (domain first)
  (:requirements :strips)
  (:predicates (done)))
