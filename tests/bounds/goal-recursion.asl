// A goal that posts itself before its plan ends, with a shrinking argument
// (docs/bounds.md, "Intention stack"): +!rprint([H | T]) posts
// !rprint(T), T a proper part of its trigger's [H | T] (3 cells, so each
// round passes 2 cells fewer); the only other post is the initial goal
// with [a, b, c], 7 cells. Frames: rprint([a, b, c]), rprint([b, c]),
// rprint([c]) (each matches [H | T]: at least 3 cells) and rprint([]):
// (7 - 3) / 2 + 2 = 4, which the run reaches.
// expect: intention_stack_depth = 4
// expect: intentions = 1
// expect: events = 1
// expect-no-warnings
!rprint([a, b, c]).
+!rprint([]) <- .print(end).
+!rprint([H | T]) <- !rprint(T); .print(H).
