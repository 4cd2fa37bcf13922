; The conditional model of Capitanelli et al. (AI*IA 2017), Fig. 5: orientations are absolute,
; so rotating ?link1 about ?joint also turns every joint that (affected ?js ?link1 ?joint) lists,
; through conditional effects. decrease-angle is the mirror of increase-angle.
; Angles are problem objects ordered by angle-before, one granularity step apart.
(define (domain articulated-conditional)
  (:requirements :strips :typing :equality :negative-preconditions :conditional-effects)
  (:types link joint angle)
  (:predicates
    (connected ?joint - joint ?link - link)
    (angle-joint ?angle - angle ?joint - joint)
    (angle-before ?a1 ?a2 - angle)
    (affected ?joint1 - joint ?link1 - link ?joint2 - joint))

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
      (angle-joint ?a2 ?joint)
      (forall (?js - joint ?a3 ?a4 - angle)
        (when (and
                (affected ?js ?link1 ?joint)
                (not (= ?js ?joint))
                (angle-joint ?a3 ?js)
                (angle-before ?a3 ?a4))
          (and
            (not (angle-joint ?a3 ?js))
            (angle-joint ?a4 ?js))))))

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
      (angle-joint ?a2 ?joint)
      (forall (?js - joint ?a3 ?a4 - angle)
        (when (and
                (affected ?js ?link1 ?joint)
                (not (= ?js ?joint))
                (angle-joint ?a3 ?js)
                (angle-before ?a4 ?a3))
          (and
            (not (angle-joint ?a3 ?js))
            (angle-joint ?a4 ?js)))))))
