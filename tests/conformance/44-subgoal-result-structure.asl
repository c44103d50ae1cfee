// A subgoal hands a structure back through its arguments: when the plan
// for '!swap(pair(a, b), P)' ends, swap(pair(a,b), pair(b,a)) is unified
// with the caller's swap(pair(a, b), P), so P = pair(b,a). A variable bound
// to a structure is compound binding.
// features: print, constraint, subgoal, goal-bindings, compound-binding
// tight: intention_stack_depth intentions events beliefs
//
// Derivation (one intention):
//   !swap(pair(a, b), P): A = a, B = b, the plan binds Q = pair(b, a);
//                         when it ends, P = pair(b,a)
//   .print(P)                                     -> pair(b,a)
// Expected stdout:
//   pair(b,a)
!main.
+!main <-
    !swap(pair(a, b), P);
    .print(P).
+!swap(pair(A, B), Q) <- Q = pair(B, A).
