; Swap: d1 from home to the office, d2 from the office to home.
(define (problem briefcase-p03)
  (:domain briefcase)
  (:objects home office - location d1 d2 - portable)
  (:init (at-briefcase home) (at d1 home) (at d2 office))
  (:goal (and (at d1 office) (at d2 home))))
