; expect: solvable
(define (problem empty-forms-1) (:domain empty-forms)
  (:objects c - cup p - plate)
  (:goal (and (clean c) (clean p) (clean spare)))
  (:init (= (total-cost) 0))
  (:metric minimize (total-cost)))
