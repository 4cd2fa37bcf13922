; A tower c on b on a; goal: a above c, via the derived predicate.
(define (problem towers-3)
  (:domain towers)
  (:objects a b c - block)
  (:init (on c b) (on b a) (ontable a) (clear c))
  (:goal (and (above a c) (free a))))
