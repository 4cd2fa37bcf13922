; Quirk: a UTF-8 byte order mark (Windows editors write one), comments in Latin-1 and in UTF-8.
; FF: its scanner has no rule for the BOM bytes (as far as we know it stops with a syntax error).
; Fast Downward: reads files as Latin-1, so the BOM becomes three characters before "(define": refused.
;   Non-ASCII bytes in comments are fine for both.
; artiplan: skips the BOM with a warning; comments may hold any bytes.
; expect: warning 1:1 UTF-8 byte order mark
; Commento in Latin-1: la pinza è aperta, però non troppo.
; Commento in UTF-8: la pinza Ã¨ aperta, perÃ² â€” 30Â°.
(define (domain encodings)
  (:requirements :strips)   ; Ã¼nd é
  (:predicates (open) (closed))
  (:action open-gripper     ; apre la pinza (grün, æ—¥æœ¬)
    :precondition (closed)
    :effect (and (open) (not (closed)))))