; "hall" must be a place (to be visited) and a surface (to be covered): no plan unless both parents hold.
; expect: solvable
(define (problem two-parents-1)
  (:domain two-parents)
  (:objects hall - area box - crate)
  (:init)
  (:goal (and (covered hall) (visited hall))))
