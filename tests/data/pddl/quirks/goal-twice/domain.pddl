(define (domain goal-twice)
  (:requirements :strips)
  (:predicates (a) (b)))
