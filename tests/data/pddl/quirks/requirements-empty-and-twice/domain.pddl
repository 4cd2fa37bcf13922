; Quirk: an empty "(:requirements)", then a second :requirements section (and a second :predicates).
; FF: accepts (its grammar allows any sequence of definitions). Fast Downward: an empty one is fine; since
;   version 23 it refuses a section given twice ("two ':requirements' specifications"); older versions read on.
; artiplan: accepts; the empty one means :strips, every repeated section is read and warned about.
; expect: warning 9:4 empty :requirements section; assuming :strips
; expect: warning 10:4 a second ':requirements' section
; expect: warning 13:4 a second ':predicates' section
(define (domain empty-requirements)
  (:requirements)
  (:requirements :typing)
  (:types block)
  (:predicates (clear ?b - block))
  (:predicates (on ?a ?b - block))
  (:action stack
    :parameters (?a ?b - block)
    :precondition (and (clear ?a) (clear ?b))
    :effect (and (on ?a ?b) (not (clear ?b)))))
