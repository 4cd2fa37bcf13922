; expect: solvable
(define (problem no-requirements-1) (:domain no-requirements)
  (:objects a b - lamp)
  (:init)
  (:goal (and (lit a) (warm b))))
