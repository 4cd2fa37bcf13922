; expect: solvable
(define (problem predicate-twice-1) (:domain predicate-twice)
  (:objects job)
  (:init (ready job))
  (:goal (done job)))
