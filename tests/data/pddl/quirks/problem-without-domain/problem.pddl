; Quirk: a problem without a (:domain ...) section.
; FF: accepts (as far as we know it does not need the name). Fast Downward: refuses (":domain" expected).
; artiplan: accepts, with a warning, for the domain it was given.
; expect: warning 6:1 no (:domain ...) section
; expect: solvable
(define (problem lonely-1)
  (:init)
  (:goal (done)))
