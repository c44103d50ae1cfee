// Backtracking into internal actions in a context, as Jason 3.3.2 does it:
// .member, .nth with an unbound index, .range with an unbound variable,
// .prefix, .suffix and .sublist return an iterator of unifiers
// (jason.stdlib.member, nth, range, prefix, suffix, sublist), and when a
// later goal of the context fails the next solution is tried, in Jason's
// order; the first solution that makes the whole context hold chooses the
// plan. Recorded from Jason 3.3.2.
// features: print, subgoal, context, library, lists, beliefs, failure
//
// Derivation:
//   .member(X, [1,5,2,7]) & X > 2            1 fails, 5 holds         -> first above 2: 5
//   ... & limit(L) & X > L & X \== 5          1, 5 (is 5), 2 fail; 7    -> above the limit, not 5: 7
//   .nth(I, [a,b,a,c], a) & I > 0            I = 0 fails, I = 2        -> second a at 2
//   .range(V, 1, 10) & V * V > 20            1..4 fail, 5 holds        -> first square above 20: 5
//   .prefix(P, [1,2,3]) & .length(P, 1)      [1,2,3], [1,2], then [1]  -> prefix of one: [1]
//   .suffix(S, [1,2,3]) & .length(S, 1)      [1,2,3], [2,3], then [3]  -> suffix of one: [3]
//   .sublist(S, [a,b,c]) & .length(S, 2) & not .member(a, S)
//                                            [a,b] has a; then [b,c]   -> sublist: [b,c]
//   !none: .member(X, [1, 2]) & X > 5 never holds: no applicable plan,
//   so -!none runs                                                     -> no plan applies
limit(3).
!go.
+!go : .member(X, [1, 5, 2, 7]) & X > 2 <- .print("first above 2: ", X); !more.
+!more : .member(X, [1, 5, 2, 7]) & limit(L) & X > L & X \== 5 <- .print("above the limit, not 5: ", X); !idx.
+!idx : .nth(I, [a, b, a, c], a) & I > 0 <- .print("second a at ", I); !rng.
+!rng : .range(V, 1, 10) & V * V > 20 <- .print("first square above 20: ", V); !pre.
+!pre : .prefix(P, [1, 2, 3]) & .length(P, 1) <- .print("prefix of one: ", P); !suf.
+!suf : .suffix(S, [1, 2, 3]) & .length(S, 1) <- .print("suffix of one: ", S); !sub.
+!sub : .sublist(S, [a, b, c]) & .length(S, 2) & not .member(a, S) <- .print("sublist: ", S); !none.
+!none : .member(X, [1, 2]) & X > 5 <- .print("never").
-!none <- .print("no plan applies"); .stopMAS.
