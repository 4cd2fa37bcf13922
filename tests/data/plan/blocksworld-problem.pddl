; c is on a; goal: a on b on c.
(define (problem blocks-3)
  (:domain blocksworld)
  (:objects a b c - block)
  (:init (clear c) (clear b) (on c a) (ontable a) (ontable b) (handempty))
  (:goal (and (on a b) (on b c))))
