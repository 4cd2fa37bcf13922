; Two joints, two links, 90 degree steps. CRLF, like the domain.
; expect: solvable
(define (problem catena-2)
  (:domain CATENA-ARTICOLATA)
  (:objects j1 j2 - joint l1 l2 - link d0 d90 d180 d270 - angle)
  (:init (angle-joint d0 j1) (angle-joint d0 j2)
         (angle-link d0 l1) (angle-link d0 l2)
         (affected j1 l1 j2) (affected j1 l2 j2) (affected j2 l2 j2)   ; j1 porta tutta la catena
         (next d0 d90) (next d90 d180) (next d180 d270) (next d270 d0))
  (:goal (and (angle-joint d90 j1) (angle-joint d180 j2) (angle-link d90 l1) (angle-link d270 l2))))
