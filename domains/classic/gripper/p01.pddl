; One ball from room a to room b.
(define (problem gripper-p01)
  (:domain gripper)
  (:objects rooma roomb - room ball1 - ball left right - gripper)
  (:init (at-robby rooma) (at ball1 rooma) (free left) (free right))
  (:goal (at ball1 roomb)))
