; Invert the tower c-on-b-on-a so that a ends up above c.
(define (problem towers-derived-p02)
  (:domain towers-derived)
  (:objects a b c - block)
  (:init (on c b) (on b a) (ontable a))
  (:goal (above a c)))
