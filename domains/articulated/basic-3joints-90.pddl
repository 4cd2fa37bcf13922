; A 3-link object at 90 degrees in the basic model. Hidden link l0 fixes the frame through j1.
; Initial joint angles 0,0,0; goal 90,0,270: optimal plan length 2.
(define (problem basic-3joints-90)
  (:domain articulated-basic)
  (:objects l0 l1 l2 l3 - link j1 j2 j3 - joint d0 d90 d180 d270 - angle)
  (:init
    (connected j1 l0) (connected j1 l1)
    (connected j2 l1) (connected j2 l2)
    (connected j3 l2) (connected j3 l3)
    (angle-before d0 d90) (angle-before d90 d180) (angle-before d180 d270) (angle-before d270 d0)
    (angle-joint d0 j1) (angle-joint d0 j2) (angle-joint d0 j3))
  (:goal (and (angle-joint d90 j1) (angle-joint d0 j2) (angle-joint d270 j3))))
