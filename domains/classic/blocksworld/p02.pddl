; The Sussman anomaly: c on a; build a on b on c.
(define (problem blocksworld-p02)
  (:domain blocksworld)
  (:objects a b c - block)
  (:init (on c a) (ontable a) (ontable b) (clear c) (clear b) (handempty))
  (:goal (and (on a b) (on b c))))
