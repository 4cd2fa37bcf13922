; A domain with a syntax error on line 5 (an unbalanced parenthesis), for plan-solve ground's error path.
(define (domain broken)
  (:requirements :strips)
  (:predicates (p))
  (:action a :parameters () :precondition (p) :effect (and (not (p)))
