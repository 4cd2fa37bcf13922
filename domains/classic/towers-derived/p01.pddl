; All on the table; b must be on c and a somewhere above c.
(define (problem towers-derived-p01)
  (:domain towers-derived)
  (:objects a b c - block)
  (:init (ontable a) (ontable b) (ontable c))
  (:goal (and (on b c) (above a c))))
