; Quirk: a name glued to the variable after it: "(at?x ?y)", "(aircraft?a)", even "?from?to".
; '?' cannot occur inside a PDDL name, so the split is unambiguous.
; FF: accepts (a name cannot contain '?', so its scanner ends the name there).
; Fast Downward: accepts (its tokenizer puts a space before every '?').
; artiplan: splits the token, with a warning at the '?'.
; expect: warning 13:25 '?' inside the name 'aircraft?a'
; expect: warning 13:43 '?' inside the name 'at?x'
; expect: warning 15:26 '?' inside the name '?from?to'
; expect: warning 16:53 '?' inside the name 'at?a'
; expect: warning 17:41 '?' inside the name 'at?a'
(define (domain name-glued)
  (:requirements :strips)
  (:predicates (aircraft?a) (place ?p) (at?x ?y))
  (:action fly
    :parameters (?a ?from?to)
    :precondition (and (aircraft ?a) (place ?to) (at?a ?from))
    :effect (and (not (at ?a ?from)) (at?a ?to))))
