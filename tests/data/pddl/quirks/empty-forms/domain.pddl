; Legal forms that strict readers trip on: ":parameters ()", ":precondition ()", "(and)" as an effect and as a
; precondition, an explicit "- object", "either", "(= (total-cost) 0)", an action without :precondition,
; a comment at the very end of the file without a newline.
; FF: accepts all. Fast Downward: accepts all (an action whose effect is empty is dropped); since version 23
;   it refuses "either" in a :types declaration, which this file does not use.
; artiplan: accepts all, silently.
(define (domain empty-forms)
  (:requirements :strips :typing :action-costs)
  (:types cup plate - object)
  (:predicates (started) (clean ?d - (either cup plate)) (nothing))
  (:functions (total-cost) - number)
  (:action start :parameters () :precondition () :effect (and (started) (increase (total-cost) 1)))
  (:action idle :parameters () :precondition (and) :effect (and))
  (:action wash :parameters (?d - (either cup plate)) :precondition (started) :effect (clean ?d)))
; the end, no newline