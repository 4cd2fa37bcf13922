; Quirk: a predicate declared twice with different parameters: which arity is meant is ambiguous.
; FF: keeps one of them (no check). Fast Downward: the later one silently wins.
; artiplan: refuses.
; expect: error 7:27 duplicate predicate 'ready'
(define (domain predicate-differently)
  (:requirements :strips)
  (:predicates (ready ?x) (ready ?x ?y)))
