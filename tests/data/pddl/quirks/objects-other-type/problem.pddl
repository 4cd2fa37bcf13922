; Quirk: an object declared twice with different types: which one is meant is ambiguous.
; FF: takes whichever its tables keep (no check). Fast Downward: refuses (23 and later) or warns (earlier).
; artiplan: refuses.
; expect: error 6:22 duplicate object 'x' of type 'box'
(define (problem objects-other-type-1) (:domain objects-other-type)
  (:objects x - ball x - box)
  (:goal (held x)))
