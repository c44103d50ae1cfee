// A predicate with rules and beliefs (docs/bounds.md): seen/1 holds its 2
// initial beliefs and the one '+seen(5)' adds, 3 of one cell each, and
// counts its one group of initial beliefs after a rule ([1]) in 4 bytes:
// 4 + 3 x 8 + 4 = 32 bytes; big/1: 4 + 8 = 12.
// The solver for the context seen(7): a top call (one goal for its exit,
// its choice point and where it starts) plus the most a clause needs: the
// stored beliefs nothing, the rule one cell (Y) and one choice point for
// big(Y): 1 cell, 1 goal, 3 choice points: 8 + 8 + 16 + 60 + 4 (the trail,
// 2 bytes rounded up) = 96 bytes.
// One intention of one frame without variables (8), 4 + 8 = 12, and its
// run queue entry (4); one event of one argument cell: 8 + 8 = 16; the
// agent state 32. Total 32 + 16 + 16 + 96 + 32 + 12 = 204 bytes.
// expect: intention_stack_depth = 1
// expect: intentions = 1
// expect: events = 1
// expect: beliefs = 4
// expect: ram_bytes = 204
// expect-no-warnings
seen(2).
seen(Y) :- big(Y).
seen(1).
big(7).
!ask.
+!ask : seen(7) <- +seen(5).
+!ask.
