; a on b; swap them.
(define (problem blocksworld-p01)
  (:domain blocksworld)
  (:objects a b - block)
  (:init (on a b) (ontable b) (clear a) (handempty))
  (:goal (on b a)))
