// A goal that counts itself down (docs/bounds.md, "Intention stack"):
// +!down(N) : N > 0 posts !down(N - 1) before it prints, so each round
// keeps its frame. The only outside post is the initial goal with 3; a
// round passes one less, and only N >= 1 (the context) recurses: down(3),
// down(2), down(1) recurse and down(0) takes the other plan:
// (3 - 1) / 1 + 2 = 4 frames. A tail call ('!down(N - 1)' last) would
// need 1.
// expect: intention_stack_depth = 4
// expect: intentions = 1
// expect: events = 1
// expect-no-warnings
!down(3).
+!down(0) <- .print(bottom).
+!down(N) : N > 0 <- !down(N - 1); .print(N).
