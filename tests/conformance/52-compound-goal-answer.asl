// A subgoal hands back a list built from pieces of its trigger
// ('+!pair(A, B, [A, B]).' has an empty body: the answer is the trigger
// itself under the plan's bindings), also when the caller passes the list
// and leaves the pieces unbound; a body builds a structure holding a list
// with a bound tail.
// features: print, constraint, subgoal, goal-bindings, compound-binding
// tight: intention_stack_depth intentions events beliefs
//
// Derivation (one intention). When a plan ends, its trigger under the
// plan's bindings is unified with the caller's goal:
//   !pair(x, f(y), L)     A = x, B = f(y); answer pair(x,f(y),[x,f(y)]),
//                         so L = [x,f(y)]                 -> [x,f(y)]
//   !pair(L, q, M)        A = [x,f(y)], B = q; M = [[x,f(y)],q]
//                                                         -> [[x,f(y)],q]
//   !pair(C, D, [c, [d]]) the trigger's [A, B] meets [c,[d]]: A = c,
//                         B = [d]; the answer pair(c,[d],[c,[d]]) gives
//                         C = c, D = [d]                  -> c [d]
//   !wrap(1, [2, 3], W)   R = w([1 | [2,3]], 1) = w([1,2,3],1); W gets it
//                                                         -> w([1,2,3],1)
// Expected stdout:
//   [x,f(y)]
//   [[x,f(y)],q]
//   c [d]
//   w([1,2,3],1)
!main.
+!main <-
    !pair(x, f(y), L);
    .print(L);
    !pair(L, q, M);
    .print(M);
    !pair(C, D, [c, [d]]);
    .print(C, " ", D);
    !wrap(1, [2, 3], W);
    .print(W).
+!pair(A, B, [A, B]).
+!wrap(X, Y, R) <- R = w([X | Y], X).
