(define (problem f) (:domain fuzz) (:objects a b - block r - room)
  (:init (on a b) (in a r) (= (weight a) 2) (= (total-cost) 0))
  (:goal (or (clear a) (forall (?x - block) (tall ?x)))) (:metric minimize (total-cost)))
