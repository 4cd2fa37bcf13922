; A problem may repeat :objects and :init, too.
; expect: warning 7:4 a second ':objects' section
; expect: warning 9:4 a second ':init' section
; expect: solvable
(define (problem empty-requirements-1) (:domain empty-requirements)
  (:objects a - block)
  (:objects b - block)
  (:init (clear a))
  (:init (clear b))
  (:goal (on a b)))
