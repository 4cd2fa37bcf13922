; Quirk: a Common Lisp block comment "#| ... |#".
; FF: refuses (a syntax error). Fast Downward: refuses ("#|" is read as a name, then the structure breaks).
; artiplan: refuses, at the "#|", and reads on after the "|#" so that the rest is checked.
; expect: error 8:3 block comment
(define (domain block-comment)
  (:requirements :strips)
  (:predicates (p))
  #| the old action
  (:action a :effect (p)) |#
  (:action b :effect (p)))
