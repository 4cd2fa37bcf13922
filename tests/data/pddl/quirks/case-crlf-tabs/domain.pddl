; Legal PDDL that hand-edited files have: names in any case (PDDL is case-insensitive), CRLF line ends,
; TAB characters between tokens. Not quirks at all: the only warning is for the glued "(At?T", there to
; check that columns stay right after TABs and CRs.
; FF: accepts. Fast Downward: accepts (it lower-cases every token; CR and TAB are white space).
; artiplan: accepts silently; a column counts a TAB as one character.
; expect: warning 14:39 '?' inside the name 'At?T'
(DEFINE (DOMAIN Tiny-Trucks)
	(:REQUIREMENTS :STRIPS :TYPING)
	(:TYPES Truck City)
	(:PREDICATES (At ?T - TRUCK ?C - city) (Road ?From ?To - CITY))
	(:ACTION Drive
		:PARAMETERS	(?t - truck ?from ?to - City)
		:PRECONDITION	(AND (at ?T ?FROM) (ROAD ?from ?TO))
		:EFFECT	(and (NOT (AT ?t ?From)) (At?T ?to))))
