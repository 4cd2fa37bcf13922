; The dash glued in :objects (FF accepts; Fast Downward reads an object named "-link").
; expect: warning 6:16 '-' glued to the type name 'joint'
; expect: solvable
(define (problem hyphen-glued-1)
  (:domain hyphen-glued)
  (:objects j1 -joint l1 l2 - link)
  (:init (attached l1 j1) (attached l2 base) (= (total-cost) 0) (= (turn-cost j1) 2) (= (turn-cost base) 1))
  (:goal (and (moved l1) (moved l2)))
  (:metric minimize (total-cost)))
