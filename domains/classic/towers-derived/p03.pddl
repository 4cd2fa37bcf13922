; a on b; put b directly above a, with a on the table.
(define (problem towers-derived-p03)
  (:domain towers-derived)
  (:objects a b - block)
  (:init (on a b) (ontable b))
  (:goal (and (above b a) (ontable a))))
