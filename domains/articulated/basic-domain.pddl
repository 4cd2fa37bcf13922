; The basic model of Capitanelli et al. (AI*IA 2017), Fig. 3: joint angles are relative
; (the angle of ?joint is the orientation of one of its links relative to the other), so a
; rotation changes the angle of one joint only. decrease-angle is the mirror of increase-angle.
; Angles are problem objects ordered by angle-before, one granularity step apart.
(define (domain articulated-basic)
  (:requirements :strips :typing :equality :negative-preconditions)
  (:types link joint angle)
  (:predicates
    (connected ?joint - joint ?link - link)
    (angle-joint ?angle - angle ?joint - joint)
    (angle-before ?a1 ?a2 - angle))

  (:action increase-angle
    :parameters (?link1 ?link2 - link ?joint - joint ?a1 ?a2 - angle)
    :precondition (and
      (connected ?joint ?link1)
      (connected ?joint ?link2)
      (not (= ?link1 ?link2))
      (angle-joint ?a1 ?joint)
      (angle-before ?a1 ?a2))
    :effect (and
      (not (angle-joint ?a1 ?joint))
      (angle-joint ?a2 ?joint)))

  (:action decrease-angle
    :parameters (?link1 ?link2 - link ?joint - joint ?a1 ?a2 - angle)
    :precondition (and
      (connected ?joint ?link1)
      (connected ?joint ?link2)
      (not (= ?link1 ?link2))
      (angle-joint ?a1 ?joint)
      (angle-before ?a2 ?a1))
    :effect (and
      (not (angle-joint ?a1 ?joint))
      (angle-joint ?a2 ?joint))))
