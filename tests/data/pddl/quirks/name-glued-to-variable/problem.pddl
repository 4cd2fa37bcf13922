; expect: solvable
(define (problem name-glued-1)
  (:domain name-glued)
  (:objects plane rome oslo)
  (:init (aircraft plane) (place rome) (place oslo) (at plane rome))
  (:goal (at plane oslo)))
