; Only the VIPs board: "bob" is no VIP, so boarding him would be wrong (the validator checks the plan).
; expect: solvable
(define (problem predicate-types-1) (:domain predicate-types)
  (:objects ann bob - person)
  (:init (vip ann) (waiting ann) (waiting bob))
  (:goal (and (served ann) (boarded ann) (not (boarded bob)))))
