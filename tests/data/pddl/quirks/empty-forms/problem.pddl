; expect: solvable
(define (problem empty-forms-1) (:domain empty-forms)
  (:objects c - cup p - plate)
  (:init (= (total-cost) 0))
  (:goal (and (clean c) (clean p)))
  (:metric minimize (total-cost)))
