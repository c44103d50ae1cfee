// A list passed to a subgoal is matched by the plan's trigger ('[First |
// Rest]'), and a subgoal hands a list back through its arguments (its
// trigger, under the plan's bindings, is unified with the caller's goal).
// features: print, subgoal, goal-bindings, compound-binding
//
// Derivation (one intention):
//   !show([1, [2, 3], f(x)])    First = 1, Rest = [[2,3],f(x)]
//     .print(First, " ", Rest)                            -> 1 [[2,3],f(x)]
//   !swap([x, y], P)            A = x, B = y; the plan binds Q = [y,x];
//                               when it ends, P = [y,x]
//   .print(P)                                             -> [y,x]
//   !show(P)                    First = y, Rest = [x]     -> y [x]
// Expected stdout:
//   1 [[2,3],f(x)]
//   [y,x]
//   y [x]
!main.
+!main <-
    !show([1, [2, 3], f(x)]);
    !swap([x, y], P);
    .print(P);
    !show(P).
+!show([First | Rest]) <- .print(First, " ", Rest).
+!swap([A, B], Q) <- Q = [B, A].
