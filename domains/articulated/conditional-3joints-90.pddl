; A 3-link object at 90 degrees in the conditional model: (angle-joint ?a ?j_i) is the absolute
; orientation of link l_i. Turning joint j_i turns l_i..l3, so j_i's rotation affects j_{i+1}..j3,
; listed for both links of j_i so that both groundings mean that same physical rotation.
; Initial orientations 0,0,0; goal 90,90,0: optimal plan length 2.
(define (problem conditional-3joints-90)
  (:domain articulated-conditional)
  (:objects l0 l1 l2 l3 - link j1 j2 j3 - joint d0 d90 d180 d270 - angle)
  (:init
    (connected j1 l0) (connected j1 l1)
    (connected j2 l1) (connected j2 l2)
    (connected j3 l2) (connected j3 l3)
    (angle-before d0 d90) (angle-before d90 d180) (angle-before d180 d270) (angle-before d270 d0)
    (affected j2 l1 j1) (affected j3 l1 j1) (affected j2 l0 j1) (affected j3 l0 j1)
    (affected j3 l2 j2) (affected j3 l1 j2)
    (angle-joint d0 j1) (angle-joint d0 j2) (angle-joint d0 j3))
  (:goal (and (angle-joint d90 j1) (angle-joint d90 j2) (angle-joint d0 j3))))
