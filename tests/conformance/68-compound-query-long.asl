// Test goals take apart stored terms of nine elements: '?nums([H | T])'
// on a list of nine integers and '?rec(f(A, B))' on a structure holding
// one; every term involved is well inside the 32 cells a term may hold.
// features: print, beliefs, test-goal, compound-binding
// tight: intention_stack_depth intentions events
//
// Derivation (one intention; the beliefs raise no events):
//   ?nums([H | T])    H = 1, T = [2,..,9]       -> 1 [2,3,4,5,6,7,8,9]
//   ?rec(f(A, B))     A = x, B = [1,..,9]       -> x [1,2,3,4,5,6,7,8,9]
// Expected stdout:
//   1 [2,3,4,5,6,7,8,9]
//   x [1,2,3,4,5,6,7,8,9]
nums([1, 2, 3, 4, 5, 6, 7, 8, 9]).
rec(f(x, [1, 2, 3, 4, 5, 6, 7, 8, 9])).
!main.
+!main <-
    ?nums([H | T]);
    .print(H, " ", T);
    ?rec(f(A, B));
    .print(A, " ", B).
