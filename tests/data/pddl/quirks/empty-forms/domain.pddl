; Legal forms that strict readers trip on: ":parameters ()", ":precondition ()", "(and)" as an effect and as a
; precondition, an explicit "- object", "either", "(= (total-cost) 0)", an action without :precondition,
; a comment at the very end of the file without a newline, a requirement listed twice, :constants after
; :predicates (the problem has :goal before :init).
; FF: accepts all. Fast Downward: accepts all but the problem's order (an empty effect drops the action); since 23
;   it refuses "either" in a :types declaration, which this file does not use.
; artiplan: accepts all, silently.
(define (domain empty-forms)
  (:requirements :strips :typing :action-costs :strips)
  (:types cup plate - object)
  (:predicates (started) (clean ?d - (either cup plate)) (nothing))
  (:constants spare - cup)
  (:functions (total-cost) - number)
  (:action start :parameters () :precondition () :effect (and (started) (increase (total-cost) 1)))
  (:action idle :parameters () :precondition (and) :effect (and))
  (:action wash :parameters (?d - (either cup plate)) :precondition (started) :effect (clean ?d))
  (:action wipe :parameters (?d - plate) :effect (and)))
; the end, no newline