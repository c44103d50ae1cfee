// `for` loops over rules whose bodies enumerate internal actions, as Jason
// 3.3.2 runs them: the loop's body runs once per solution of the rule, the
// rule's solutions coming from backtracking into .member and .range
// (jason.stdlib.member, range) in its body. Recorded from Jason 3.3.2.
// features: print, for, library, lists, rules
//
// Derivation:
//   for (shared(X, [a, b, c], [c, b])): a is not in [c, b]; b, c are   -> shared b, shared c
//   for (pair(X, Y)): X, Y from 1 to 3 with X < Y: (1,2), (1,3), (2,3);
//   .print joins its arguments                                          -> pair 12, pair 13, pair 23
shared(X, A, B) :- .member(X, A) & .member(X, B).
pair(X, Y) :- .range(X, 1, 3) & .range(Y, 1, 3) & X < Y.
!go.
+!go <- for (shared(X, [a, b, c], [c, b])) { .print("shared ", X) }; for (pair(X, Y)) { .print("pair ", X, Y) }; .stopMAS.
