; Quirk: a type declared twice in :types with different parents ("area - place", later "area crate -
; surface"): it then has both supertypes, and an object of it belongs to each of them.
; Fast Downward: accepts; it collects every (type, parent) pair and takes the transitive closure.
; FF: its type table keeps one entry per name (so the second parent is all it knows, as far as we can tell).
; artiplan: one type with both parents, with a warning; a repeat with the same parent is only noted.
; expect: warning 12:11 type 'area' is declared again, under 'surface'
; expect: warning 13:11 type 'crate' is declared twice
(define (domain two-parents)
  (:requirements :strips :typing)
  (:types place surface - object
          area - place
          area crate - surface
          crate - surface)
  (:predicates (visited ?p - place) (covered ?s - surface))
  (:action visit
    :parameters (?p - place)
    :effect (visited ?p))
  (:action cover
    :parameters (?s - surface)
    :precondition (visited ?s)
    :effect (covered ?s)))
