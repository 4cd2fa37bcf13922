; A type and a predicate with the same name: types and predicates are separate name spaces in PDDL.
; FF: accepts. Fast Downward: accepts, warning of a "name clash between type and predicate" (it also lets
;   type names act as predicates, which makes the name ambiguous for it).
; artiplan: accepts silently (a type is never used as a predicate here; see type-as-predicate).
(define (domain same-name)
  (:requirements :strips :typing)
  (:types part temperature)
  (:constants cold hot - temperature)
  (:predicates (temperature ?p - part ?t - temperature))
  (:action heat
    :parameters (?p - part)
    :precondition (temperature ?p cold)
    :effect (and (not (temperature ?p cold)) (temperature ?p hot))))
