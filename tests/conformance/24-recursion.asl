// Non-tail recursion to a fixed depth: '!down(N - 1)' is not the last
// formula of its plan, so every level keeps its frame; the stack grows to
// 11 frames (down(10) .. down(0)) and unwinds printing 1 .. 10. The
// analysis bounds it from the count: the only outside post passes 10, each
// round passes N - 1, and the context N > 0 lets only 1 and more recurse.
// features: print, arith, context, subgoal, recursion
// tight: intention_stack_depth intentions events
//
// Derivation (one intention): down(10) .. down(1) take plan 2 and wait for
// down(N - 1); down(0) takes plan 1 and prints bottom with 11 frames on the
// stack; then down(1) .. down(10) each print their N and end.
// Bounds: the run reaches 11 frames, 1 intention, 1 event, no beliefs.
// Expected stdout:
//   bottom
//   1
//   2
//   ...
//   10
!down(10).
+!down(0) <- .print(bottom).
+!down(N) : N > 0 <- !down(N - 1); .print(N).
