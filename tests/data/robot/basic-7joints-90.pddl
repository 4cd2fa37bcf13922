; A 7-link object at 90 degrees in the basic model (relative joint angles), for the targets tests.
; Initial: straight (all joints 0). Goal: the angles plan-7.txt reaches.
(define (problem basic-7joints-90)
  (:domain articulated-basic)
  (:objects l0 l1 l2 l3 l4 l5 l6 l7 - link j1 j2 j3 j4 j5 j6 j7 - joint d0 d90 d180 d270 - angle)
  (:init
    (connected j1 l0) (connected j1 l1) (connected j2 l1) (connected j2 l2)
    (connected j3 l2) (connected j3 l3) (connected j4 l3) (connected j4 l4)
    (connected j5 l4) (connected j5 l5) (connected j6 l5) (connected j6 l6)
    (connected j7 l6) (connected j7 l7)
    (angle-before d0 d90) (angle-before d90 d180) (angle-before d180 d270) (angle-before d270 d0)
    (angle-joint d0 j1) (angle-joint d0 j2) (angle-joint d0 j3) (angle-joint d0 j4)
    (angle-joint d0 j5) (angle-joint d0 j6) (angle-joint d0 j7))
  (:goal (and (angle-joint d90 j1) (angle-joint d270 j2) (angle-joint d270 j3) (angle-joint d90 j4)
              (angle-joint d90 j5) (angle-joint d90 j6) (angle-joint d270 j7))))
