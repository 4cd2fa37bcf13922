; Quirk: "home" is a domain constant and an object of the problem, with the same type.
; FF: accepts. Fast Downward: versions before 23 print "duplicate object" and go on; 23 and later refuse.
; artiplan: accepts, with a warning, and uses the constant; with another type it is an error.
; expect: warning 7:24 object 'home' is also a domain constant
; expect: solvable
(define (problem constants-and-objects-1) (:domain constants-and-objects)
  (:objects r1 - robot home - room kitchen - room)
  (:init (in r1 kitchen) (door kitchen home))
  (:goal (in r1 home)))
