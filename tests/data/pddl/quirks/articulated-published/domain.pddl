; An articulated chain written the way a published benchmark writes it: CRLF line ends, Italian comments
; with non-ASCII bytes (UTF-8 and Latin-1), and the typed-list dash glued to the type name.
; FF: accepts (an FF-style reader solves such files). Fast Downward: refuses ("-joint" in a parameter list).
; artiplan: accepts with a warning for each glued dash, grounds and solves.
; expect: warning 15:21 '-' glued to the type name 'angle'
; expect: warning 16:18 '-' glued to the type name 'joint'
; expect: warning 20:25 '-' glued to the type name 'joint'
; expect: warning 23:30 '-' glued to the type name 'link'
; Modello condizionale: ruotare un giunto sposta le maglie che seguono; passo di 90Â°.
; Latin-1: la catena è sul tavolo, il gomito può ruotare.
(define (domain catena-articolata)
  (:requirements :strips :typing :conditional-effects)
  (:types joint link angle)
  (:predicates
    (angle-joint ?a -angle ?j - joint)          ; l'angolo del giunto
    (affected ?j -joint ?l - link ?j1 - joint)  ; j muove la maglia l, che porta il giunto j1
    (angle-link ?a - angle ?l - link)
    (next ?a1 ?a2 - angle))                     ; senso antiorario, +90Â°
  (:action increase-angle
    :parameters (?j ?j1 -joint ?a1 ?a2 - angle)   ; ruota j e sposta ciÃ² che segue
    :precondition (and (angle-joint ?a1 ?j) (next ?a1 ?a2))
    :effect (and (not (angle-joint ?a1 ?j)) (angle-joint ?a2 ?j)
                 (forall (?l -link ?b1 ?b2 - angle)
                   (when (and (affected ?j ?l ?j1) (angle-link ?b1 ?l) (next ?b1 ?b2))
                         (and (not (angle-link ?b1 ?l)) (angle-link ?b2 ?l)))))))
