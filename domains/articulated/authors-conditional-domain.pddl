; The conditional model as the seed authors encode it with their benchmark (Capitanelli et al., AI*IA 2017,
; Fig. 5, in their naming): (HasAngle ?a ?j) is the absolute orientation of the link downstream of ?j.
; Rotating ?link1 about ?joint is allowed unless ?link1 is Fixed (the ground link is); it steps ?joint and
; every ?js that (Affected ?js ?link1 ?joint) lists. Problems list Affected for both links of a joint:
; the downstream link moves the downstream joints, the upstream link moves the upstream joints.
(define (domain ArticulatedObject)
  (:requirements :strips :typing :equality :negative-preconditions :conditional-effects)
  (:types Link Joint Angle)
  (:predicates
    (Connected ?joint - Joint ?link - Link)
    (Fixed ?link - Link)
    (HasAngle ?angle - Angle ?joint - Joint)
    (AngleOrd ?a1 ?a2 - Angle)
    (Affected ?joint1 - Joint ?link1 - Link ?joint2 - Joint))

  (:action IncreaseAngle
    :parameters (?link1 ?link2 - Link ?joint - Joint ?a1 ?a2 - Angle)
    :precondition (and
      (Connected ?joint ?link1)
      (Connected ?joint ?link2)
      (not (= ?link1 ?link2))
      (not (Fixed ?link1))
      (HasAngle ?a1 ?joint)
      (AngleOrd ?a1 ?a2))
    :effect (and
      (not (HasAngle ?a1 ?joint))
      (HasAngle ?a2 ?joint)
      (forall (?js - Joint ?a3 ?a4 - Angle)
        (when (and
                (Affected ?js ?link1 ?joint)
                (not (= ?js ?joint))
                (HasAngle ?a3 ?js)
                (AngleOrd ?a3 ?a4))
          (and
            (not (HasAngle ?a3 ?js))
            (HasAngle ?a4 ?js))))))

  (:action DecreaseAngle
    :parameters (?link1 ?link2 - Link ?joint - Joint ?a1 ?a2 - Angle)
    :precondition (and
      (Connected ?joint ?link1)
      (Connected ?joint ?link2)
      (not (= ?link1 ?link2))
      (not (Fixed ?link1))
      (HasAngle ?a1 ?joint)
      (AngleOrd ?a2 ?a1))
    :effect (and
      (not (HasAngle ?a1 ?joint))
      (HasAngle ?a2 ?joint)
      (forall (?js - Joint ?a3 ?a4 - Angle)
        (when (and
                (Affected ?js ?link1 ?joint)
                (not (= ?js ?joint))
                (HasAngle ?a3 ?js)
                (AngleOrd ?a4 ?a3))
          (and
            (not (HasAngle ?a3 ?js))
            (HasAngle ?a4 ?js)))))))
