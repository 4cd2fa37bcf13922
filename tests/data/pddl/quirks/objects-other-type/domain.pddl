(define (domain objects-other-type)
  (:requirements :strips :typing)
  (:types ball box)
  (:predicates (held ?b - ball)))
