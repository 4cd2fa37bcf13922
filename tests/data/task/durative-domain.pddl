; Durative actions are outside the supported fragment: plan-solve ground must exit 3.
(define (domain timed)
  (:requirements :durative-actions)
  (:predicates (p))
  (:durative-action a :parameters () :duration (= ?duration 1)
    :condition (at start (p)) :effect (at end (not (p)))))
