// `for` loops over internal actions on lists, as Jason 3.3.2 runs them: the body
// runs once per solution of the query, in Jason's order (its iterator of
// unifiers: jason.stdlib.member, nth, sublist, prefix, suffix).
// Recorded from Jason 3.3.2.
// features: print, for, library, lists
//
// Derivation:
//   .member(X, [a, f(b), [c]])      each element           -> member a, member f(b), member [c]
//   .member(V, [1,5,2,7]) & V > 1   5, 2, 7                -> above 1: 5, above 1: 2, above 1: 7
//   .nth(K, [x, y, x], E)           each index and element -> nth 0 x, nth 1 y, nth 2 x
//   .nth(P, [x, y, x], x)           the indices of x       -> x at 0, x at 2
//   .sublist(S, [1, 2])             [1,2], [1], [2], []    -> sublist ...
//   .prefix(Q, [1, 2])              [1,2], [1], []         -> prefix ...
//   .suffix(R, [1, 2])              [1,2], [2], []         -> suffix ...
!go.
+!go <- !members; !nths; !parts; .stopMAS.
+!members <-
    for (.member(X, [a, f(b), [c]])) { .print("member ", X) };
    for (.member(V, [1, 5, 2, 7]) & V > 1) { .print("above 1: ", V) }.
+!nths <-
    for (.nth(K, [x, y, x], E)) { .print("nth ", K, " ", E) };
    for (.nth(P, [x, y, x], x)) { .print("x at ", P) }.
+!parts <-
    for (.sublist(S, [1, 2])) { .print("sublist ", S) };
    for (.prefix(Q, [1, 2])) { .print("prefix ", Q) };
    for (.suffix(R, [1, 2])) { .print("suffix ", R) }.
