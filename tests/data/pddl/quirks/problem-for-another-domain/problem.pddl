; Quirk: the problem names another domain than the one given (a case difference alone is the same name).
; FF: refuses, as far as we know. Fast Downward: refuses ("The domain name specified by the task ... does not
;   match").
; artiplan: refuses: the files probably do not belong together.
; expect: error 6:36 the problem is for domain 'second'
(define (problem other-1) (:domain second)
  (:goal (done)))
