; Quirk: a non-ASCII character in a name (outside a comment).
; FF: refuses (its names are ASCII letters, digits, '-' and '_').
; Fast Downward: refuses (it checks that everything outside comments is ASCII).
; artiplan: refuses, at the name.
; expect: error 8:17 non-ASCII character in the name
(define (domain non-ascii)
  (:requirements :strips)
  (:predicates (città ?c)))
