// Internal actions in rule bodies, as Jason 3.3.2 proves them: a rule's
// body is a logical consequence like a context, an internal action one
// goal of it, backtracked into like a belief (Rule, LogExpr and
// InternalActionLiteral.logicalConsequence); a context enumerates the
// rules' solutions until one makes it hold. Recorded from Jason 3.3.2.
// features: print, subgoal, context, library, lists, rules, recursion
//
// Derivation:
//   last([a,b,c], X)     .length gives 3, .nth(2, ...) gives c       -> last c
//   common(X, [1,2,3,4], [4,3,9]) & X > 3: 1 and 2 are not in the second
//                        list, 3 is but fails X > 3; then 4          -> common above 3: 4
//   longer([a,b,c], [d]) 3 > 1; longer([d], [a,b]) fails             -> longer holds
//   all_in([b, a], ...)  recursion on the list, .member each; a, z: z fails -> all in
//   pair(X, Y) & X + Y == 5: (1,2), (1,3), then (2,3)                -> pair 2 3
last(L, X) :- .length(L, N) & .nth(N - 1, L, X).
common(X, A, B) :- .member(X, A) & .member(X, B).
size(L, N) :- .length(L, N).
longer(A, B) :- size(A, N) & size(B, M) & N > M.
all_in([], _).
all_in([H | T], L) :- .member(H, L) & all_in(T, L).
pair(X, Y) :- .member(X, [1, 2, 3]) & .member(Y, [1, 2, 3]) & X < Y.
!go.
+!go : last([a, b, c], X) <- .print("last ", X); !c1.
+!c1 : common(X, [1, 2, 3, 4], [4, 3, 9]) & X > 3 <- .print("common above 3: ", X); !c2.
+!c2 : longer([a, b, c], [d]) & not longer([d], [a, b]) <- .print("longer holds"); !c3.
+!c3 : all_in([b, a], [a, b, c]) & not all_in([a, z], [a, b, c]) <- .print("all in"); !c4.
+!c4 : pair(X, Y) & X + Y == 5 <- .print("pair ", X, " ", Y); .stopMAS.
