; expect: solvable
(define (problem same-name-1) (:domain same-name)
  (:objects axle - part)
  (:init (temperature axle cold))
  (:goal (temperature axle hot)))
