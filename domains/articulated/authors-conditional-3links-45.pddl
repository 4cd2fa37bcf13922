; Articulated object, authors model: 3 joints at 45 deg (8 orientations).
; plan-solve generate --model authors --joints 3 --granularity 45 --seed 1 --init straight --distribution normal --sigma 90
; initial orientations (deg, l1..ln): 0 0 0
; goal orientations (deg, l1..ln): 90 315 0
; plan length with downstream rotations only (an upper bound on the optimum): 6
(define (problem articulated-authors-3j-45deg-s1)
  (:domain ArticulatedObject)
  (:objects
    Link_0 Link_1 Link_2 Link_3 - Link
    Joint_1 Joint_2 Joint_3 - Joint
    Angle_0 Angle_45 Angle_90 Angle_135 Angle_180 Angle_225 Angle_270 Angle_315 - Angle)
  (:init
    (Fixed Link_0)
    (Connected Joint_1 Link_0) (Connected Joint_1 Link_1) (Connected Joint_2 Link_1)
    (Connected Joint_2 Link_2) (Connected Joint_3 Link_2) (Connected Joint_3 Link_3)
    (AngleOrd Angle_0 Angle_45) (AngleOrd Angle_45 Angle_90) (AngleOrd Angle_90 Angle_135)
    (AngleOrd Angle_135 Angle_180) (AngleOrd Angle_180 Angle_225) (AngleOrd Angle_225 Angle_270)
    (AngleOrd Angle_270 Angle_315) (AngleOrd Angle_315 Angle_0)
    (Affected Joint_2 Link_1 Joint_1) (Affected Joint_3 Link_1 Joint_1)
    (Affected Joint_3 Link_2 Joint_2) (Affected Joint_1 Link_1 Joint_2)
    (Affected Joint_1 Link_2 Joint_3) (Affected Joint_2 Link_2 Joint_3)
    (HasAngle Angle_0 Joint_1) (HasAngle Angle_0 Joint_2) (HasAngle Angle_0 Joint_3)
  )
  (:goal (and
    (HasAngle Angle_90 Joint_1) (HasAngle Angle_315 Joint_2) (HasAngle Angle_0 Joint_3)
  ))
)
