; The conditional model with rotations of either side of a joint, exact in physical terms: the object lies
; free on the table, (angle-joint ?a ?j) is the absolute orientation of the link downstream of ?j in the
; table's frame, and the hidden link l0 (the frame itself) is fixed. Turning ?link about ?joint turns the
; whole side of the chain that ?link is on, the other side held: (turns-with ?js ?link ?joint) lists the
; joints whose orientation turns, the pivot's own included exactly when the downstream side turns.
(define (domain articulated-two-sided)
  (:requirements :strips :typing :negative-preconditions :conditional-effects)
  (:types link joint angle)
  (:predicates
    (connected ?joint - joint ?link - link)
    (fixed ?link - link)
    (angle-joint ?angle - angle ?joint - joint)
    (angle-before ?a1 ?a2 - angle)
    (turns-with ?js - joint ?link - link ?joint - joint))

  (:action turn-ccw
    :parameters (?link - link ?joint - joint)
    :precondition (and (connected ?joint ?link) (not (fixed ?link)))
    :effect (forall (?js - joint ?a1 ?a2 - angle)
      (when (and (turns-with ?js ?link ?joint) (angle-joint ?a1 ?js) (angle-before ?a1 ?a2))
        (and (not (angle-joint ?a1 ?js)) (angle-joint ?a2 ?js)))))

  (:action turn-cw
    :parameters (?link - link ?joint - joint)
    :precondition (and (connected ?joint ?link) (not (fixed ?link)))
    :effect (forall (?js - joint ?a1 ?a2 - angle)
      (when (and (turns-with ?js ?link ?joint) (angle-joint ?a1 ?js) (angle-before ?a2 ?a1))
        (and (not (angle-joint ?a1 ?js)) (angle-joint ?a2 ?js))))))
