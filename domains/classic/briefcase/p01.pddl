; Take the paycheck to the office and bring the briefcase back home.
(define (problem briefcase-p01)
  (:domain briefcase)
  (:objects home office - location paycheck - portable)
  (:init (at-briefcase home) (at paycheck home))
  (:goal (and (at paycheck office) (at-briefcase home))))
