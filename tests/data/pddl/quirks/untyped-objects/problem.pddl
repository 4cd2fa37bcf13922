; Quirk: objects without a type in a typed domain. They are of type object, so they fit only parameters of
; type object (here: look, not take).
; FF: accepts (type object). Fast Downward: accepts (type object).
; artiplan: accepts, with one warning listing them.
; expect: warning 8:27 2 objects have no type in a typed domain ('lamp', 'chair')
; expect: solvable
(define (problem untyped-objects-1) (:domain untyped-objects)
  (:objects hammer - tool lamp chair)
  (:init)
  (:goal (and (seen lamp) (seen chair) (has hammer))))
