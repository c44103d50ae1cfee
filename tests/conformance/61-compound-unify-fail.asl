// A unification of lists that cannot hold is a false constraint: the goal
// fails, its '-!try(L)' plan receives the list, and the caller continues;
// shapes that do match bind head, second element and rest; a structure
// never unifies with one of another arity.
// features: print, constraint, subgoal, failure, compound-binding
// tight: intention_stack_depth intentions events beliefs
//
// Derivation (one intention):
//   !try([1])          [A, B | C] = [1] is false: -!try([1])
//                                                -> short [1]
//   !try([1, 2, 3])    A = 1, B = 2, C = [3]     -> 12[3]
//   !try(f(a))         a structure is no list: false
//                                                -> short f(a)
//   !arity             f(a) = f(a, b) is false: -!arity
//                                                -> arity differs
//   .print(end)                                  -> end
// Expected stdout:
//   short [1]
//   12[3]
//   short f(a)
//   arity differs
//   end
!main.
+!main <- !try([1]); !try([1, 2, 3]); !try(f(a)); !arity; .print(end).
+!try(L) <- [A, B | C] = L; .print(A, B, C).
-!try(L) <- .print("short ", L).
+!arity <- X = f(a); X = f(a, b); .print("same").
-!arity <- .print("arity differs").
