; Quirk: a unary predicate as the type of a quantified variable, "(exists (?p - vip) ...)". PDDL 1.2 let
; unary predicates act as types; the original IPC 2000 miconic ADL domain writes its conflict groups so.
; FF: accepted the IPC 2000 domain, as far as we know. Fast Downward: older versions read a quantified
;   variable's type as the atom (type ?v), which matches the predicate; newer ones report the unknown type.
; artiplan: reads (exists (?p - vip) c) as (exists (?p) (and (vip ?p) c)), forall with imply, and
;   (forall (?p - vip) e) in an effect as (forall (?p) (when (vip ?p) e)); a warning at each variable.
; expect: warning 16:28 'vip' is a unary predicate, not a type
; expect: warning 20:28 'vip' is a unary predicate, not a type
; expect: warning 17:22 'vip' is a unary predicate, not a type
(define (domain predicate-types)
  (:requirements :adl)
  (:types person)
  (:predicates (vip ?p - person) (waiting ?p - person) (boarded ?p - person) (served ?p - person))
  (:action board-vips
    :parameters ()
    :precondition (exists (?p - vip) (waiting ?p))
    :effect (forall (?q - vip) (boarded ?q)))
  (:action close
    :parameters ()
    :precondition (forall (?q - vip) (boarded ?q))
    :effect (forall (?p - person) (served ?p))))
