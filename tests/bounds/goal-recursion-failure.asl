// Failure plans inside a recursion that shrinks (docs/bounds.md): the six
// frames p([a..e]) .. p([]) stand (5 rounds below the deepest), then
// p([]) fails: -!p runs on top (7), prints, fails, and the failure goes to
// p([e]), whose -!p runs on top of it all (8), and so on down to
// p([a..e]) (12); its -!p fails with nothing below to handle it.
// Bound: 1 + 0 (no other subgoal) + 1 (a failure plan) for the deepest
// round, + 5 x (1 + 1) for the rounds below it = 12, which the run reaches.
// expect: intention_stack_depth = 12
// expect: intentions = 1
// expect-no-warnings
!p([a, b, c, d, e]).
+!p([]) <- .fail.
+!p([H | T]) <- !p(T); .print(H).
-!p(L) <- .print(failed(L)); .fail.
