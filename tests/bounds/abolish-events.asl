// .abolish's events (docs/bounds.md, ".abolish"): b/1 holds its 3 initial
// beliefs, and '.abolish(b(_))' may remove all of them, each posting an
// external -b event whose plan starts an intention of its own. The
// exploration follows 0 to 3 removals: 3 events at once after the step.
// One event is taken per cycle: the first starts an intention while the
// caller runs its last formula and ends; then each intention prints
// while the next event starts another, so 2 are alive at most.
// expect: intention_stack_depth = 1
// expect: intentions = 2
// expect: events = 3
// expect-no-warnings
b(1).
b(2).
b(3).
!go.
+!go <- .abolish(b(_)); .print(done).
-b(X) <- .print(X).
