; Quirk: a predicate declared twice, identically ("?x" and "?x - object" are the same).
; FF: accepts. Fast Downward: accepts (the later declaration silently replaces the earlier one).
; artiplan: accepts, with a warning; the repeat is dropped. Declared twice differently it is an error
;   (predicate-declared-differently).
; expect: warning 9:16 predicate 'ready' is declared twice
(define (domain predicate-twice)
  (:requirements :strips :typing)
  (:predicates (ready ?x) (done ?x)
               (ready ?x - object))
  (:action finish :parameters (?x) :precondition (ready ?x) :effect (done ?x)))
