; Two documents to the office in one trip.
(define (problem briefcase-p02)
  (:domain briefcase)
  (:objects home office - location d1 d2 - portable)
  (:init (at-briefcase home) (at d1 home) (at d2 home))
  (:goal (and (at d1 office) (at d2 office))))
