// An internal action used as a goal is retried on backtracking as often as
// it has solutions: a .range whose bounds the analysis does not know (M is
// what .length gave, which it does not follow), or whose step may be 0,
// has no bound, and the goal is an error. One whose bounds are known (N
// is 3, from the goal), and the list actions, are bounded.
!go(3).
+!go(N) <- for (.range(I, 1, N)) { .print(I) }; for (.member(X, [a, b])) { .print(X) }; !count([a, b]).
+!count(L) <- .length(L, M); for (.range(I, 1, M)) { .print(I) }.
// expected-error@-1:35 {{the solutions of '.range' have no bound}}
!step.
+!step : .range(I, 1, 5, 0) & I > 2 <- .print(I).
// expected-error@-1:10 {{the solutions of '.range' have no bound}}
