; Quirk: an object declared twice in :objects with the same type.
; FF: accepts. Fast Downward: versions before 23 warn ("duplicate object"); 23 and later refuse.
; artiplan: accepts with a warning (the repeat is dropped); with another type it is an error (objects-other-type).
; expect: warning 7:16 object 'b1' is declared twice
; expect: solvable
(define (problem objects-repeated-1) (:domain objects-repeated)
  (:objects b1 b1 b2 - ball)
  (:init)
  (:goal (and (held b1) (held b2))))
