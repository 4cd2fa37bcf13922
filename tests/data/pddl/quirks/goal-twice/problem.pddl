; Quirk: two :goal sections: whether the second replaces the first or adds to it is ambiguous.
; FF: keeps the last one, as far as we know. Fast Downward: refuses (nothing but :metric may follow the goal).
; artiplan: refuses.
; expect: error 7:4 a second ':goal' section
(define (problem goal-twice-1) (:domain goal-twice)
  (:goal (a))
  (:goal (b)))
