; Quirk: a type name used as a unary predicate in a precondition, "(truck ?v)".
; FF: refuses (an undeclared predicate). Fast Downward: accepts, as a test of the type (with a warning when
;   a predicate has the same name).
; artiplan: refuses, and says that it is a type.
; expect: error 10:58 unknown predicate 'truck' ('truck' is a type
(define (domain type-as-predicate)
  (:requirements :strips :typing)
  (:types truck car - vehicle vehicle)
  (:predicates (parked ?v - vehicle))
  (:action park :parameters (?v - vehicle) :precondition (truck ?v) :effect (parked ?v)))
