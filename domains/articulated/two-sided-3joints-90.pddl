; Articulated object, two-sided model: 3 joints at 90 deg (4 orientations).
; plan-solve generate --model two-sided --joints 3 --granularity 90 --seed 1 --init straight --distribution normal --sigma 90
; initial orientations (deg, l1..ln): 0 0 0
; goal orientations (deg, l1..ln): 90 0 0
; plan length with downstream rotations only (an upper bound on the optimum): 2
(define (problem articulated-two-sided-3j-90deg-s1)
  (:domain articulated-two-sided)
  (:objects
    l0 l1 l2 l3 - link
    j1 j2 j3 - joint
    d0 d90 d180 d270 - angle)
  (:init
    (fixed l0)
    (connected j1 l0) (connected j1 l1) (connected j2 l1) (connected j2 l2) (connected j3 l2)
    (connected j3 l3)
    (angle-before d0 d90) (angle-before d90 d180) (angle-before d180 d270) (angle-before d270 d0)
    (turns-with j1 l1 j1) (turns-with j2 l1 j1) (turns-with j3 l1 j1)
    (turns-with j2 l2 j2) (turns-with j3 l2 j2) (turns-with j1 l1 j2)
    (turns-with j3 l3 j3) (turns-with j1 l2 j3) (turns-with j2 l2 j3)
    (angle-joint d0 j1) (angle-joint d0 j2) (angle-joint d0 j3)
  )
  (:goal (and
    (angle-joint d90 j1) (angle-joint d0 j2) (angle-joint d0 j3)
  ))
)
