(define (problem any) (:domain broken) (:init (p)) (:goal (not (p))))
