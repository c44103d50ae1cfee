// ARGS: --interface interface-out-errors.asi
// The agent itself is fine; the expectations for the interface file are
// written inside it.
!go.
+!go <- read_distance(D); lookup("a", N, 1.5); mylib.dist(D, N, R); .print(R).
