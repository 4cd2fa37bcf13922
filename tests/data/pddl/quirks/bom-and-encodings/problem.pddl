; No newline at the end of this file, and a comment on its last line.
; expect: solvable
(define (problem encodings-1) (:domain encodings)
  (:init (closed))
  (:goal (open)))   ; fine