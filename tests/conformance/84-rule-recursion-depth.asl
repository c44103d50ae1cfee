// Recursive rules over a list deeper than the solver's old fixed 8 levels:
// len/2 and sum/2 take a 12-element list apart, 13 nested calls each
// (the analysis sizes the solver from the list's cells: its first
// argument shrinks at every recursive call).
// features: print, rules, lists, test-goal
// tight: intention_stack_depth intentions events
//
// Derivation (one intention): L = [1, ..., 12]; ?len(L, N): N = 12;
// ?sum(L, S): S = 1 + 2 + ... + 12 = 78; then a list from a belief:
// ?items(I) gives [a, b, c], len gives 3.
// Expected stdout:
//   12 78
//   3
items([a, b, c]).
len([], 0).
len([_ | T], N) :- len(T, M) & N = M + 1.
sum([], 0).
sum([H | T], S) :- sum(T, R) & S = R + H.
!main.
+!main <-
    L = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12];
    ?len(L, N);
    ?sum(L, S);
    .print(N, " ", S);
    ?items(I);
    ?len(I, K);
    .print(K).
