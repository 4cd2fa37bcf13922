; Quirk: no :requirements at all, while the domain uses typing, negative preconditions and 'when'.
; FF: accepts (it does not check requirements). Fast Downward: accepts (it ignores requirements, except that
;   a missing section means :strips).
; artiplan: accepts, with one warning for the missing section and one for each construct used without its
;   requirement, at the first place it is used.
; expect: warning 10:1 no :requirements section
; expect: warning 11:11 uses ':types' but does not declare :typing
; expect: warning 15:24 uses 'not' but does not declare :negative-preconditions
; expect: warning 16:27 uses 'when' but does not declare :conditional-effects
(define (domain no-requirements)
  (:types lamp)
  (:predicates (lit ?l - lamp) (warm ?l - lamp) (checked ?l - lamp))
  (:action switch-on
    :parameters (?l - lamp)
    :precondition (and (not (lit ?l)))
    :effect (and (lit ?l) (when (checked ?l) (warm ?l))))
  (:action check
    :parameters (?l - lamp)
    :effect (checked ?l)))
