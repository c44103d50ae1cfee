// A .findall over a predicate of known capacity (docs/bounds.md, "Variable
// rooms"): seen/1 holds at most 4 beliefs (declared: '+seen(C)' adds a
// count, whose values the analysis does not know), one cell each. The
// result L is a list of one X per solution: 4 x (1 cell, and its list
// cell) and [], 9 cells. The frame of '+!go' holds C (1), X (1) and L (9):
// 11 cells. '.count' keeps no terms.
// expect: frame_cells = 11
// expect: beliefs = 4
// expect: intention_stack_depth = 1
// expect: intentions = 1
// expect: events = 1
// expect-no-warnings
{ capacity(seen/1, 4) }
seen(1).
seen(2).
!go.
+!go <- .count(seen(_), C); +seen(C); .findall(X, seen(X), L); .print(L).
