; The problem names its domain in another case: the same name.
; expect: solvable
(define (problem TINY-1) (:domain TINY-TRUCKS)
	(:objects T1 - Truck Rome Oslo - CITY)
	(:init (AT t1 rome) (road ROME oslo))
	(:goal (at T1 Oslo)))
