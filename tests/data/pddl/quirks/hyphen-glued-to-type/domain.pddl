; Quirk: the typed-list dash glued to its type name ("?j -joint"), in every kind of typed list.
; FF: accepts (its scanner reads '-' as a token of its own).
; Fast Downward: its tokenizer splits only at spaces and parentheses, so "-joint" stays one name: refused
;   in parameter lists ("expected a variable"), silently misread elsewhere (a constant or type named "-joint").
; artiplan: splits the token, with a warning at the dash.
; expect: warning 16:22 '-' glued to the type name 'thing'
; expect: warning 17:20 '-' glued to the type name 'joint'
; expect: warning 18:39 '-' glued to the type name 'joint'
; expect: warning 19:42 '-' glued to the type name 'joint'
; expect: warning 19:50 '-' glued to the type name 'number'
; expect: warning 21:21 '-' glued to the type name 'joint'
; expect: warning 22:31 '-' glued to the type name 'link'
; expect: warning 24:30 '-' glued to the type name 'link'
(define (domain hyphen-glued)
  (:requirements :typing :existential-preconditions :conditional-effects :action-costs)
  (:types joint link -thing thing)
  (:constants base -joint)
  (:predicates (attached ?l - link ?j -joint) (turned ?j - joint) (moved ?l - link))
  (:functions (total-cost) (turn-cost ?j -joint) -number)
  (:action turn
    :parameters (?j -joint)
    :precondition (exists (?l -link) (attached ?l ?j))
    :effect (and (turned ?j)
                 (forall (?l -link) (when (attached ?l ?j) (moved ?l)))
                 (increase (total-cost) (turn-cost ?j)))))
