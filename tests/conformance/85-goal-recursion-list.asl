// Non-tail recursion through '!' on a list's tail: each level keeps its
// frame and prints after its subgoal, so the list comes out reversed. The
// analysis bounds the stack by the list: every post of !rprint from its own
// plan passes the tail of the list its trigger matched.
// features: print, subgoal, lists, recursion
// tight: intention_stack_depth intentions events
//
// Derivation (one intention): rprint([a, b, c]) takes plan 2 and waits for
// rprint([b, c]), which waits for rprint([c]), which waits for rprint([]):
// plan 1 prints end with 4 frames on the stack; then rprint([c]),
// rprint([b, c]) and rprint([a, b, c]) print their heads and end.
// Expected stdout:
//   end
//   c
//   b
//   a
!rprint([a, b, c]).
+!rprint([]) <- .print(end).
+!rprint([H | T]) <- !rprint(T); .print(H).
