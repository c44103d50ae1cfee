// Adding a belief holding a structure that is already there changes
// nothing and triggers nothing (the comparison is deep); removing an
// absent structure is no error; a context backtracks over structured
// beliefs, undoing the bindings of a rejected solution.
// features: print, beliefs, belief-plans, context, subgoal, compound-binding
// tight: intention_stack_depth intentions
//
// Derivation (one intention; the +seen plan runs on it):
//   +seen(f([1, 2]))     new: +seen event on the same intention
//                                                   -> new f([1,2])
//   +seen(f([1, 2]))     already there: no change, no event
//   +seen(f([1, 3]))     new (differs in the last element)
//                                                   -> new f([1,3])
//   -seen(f([9 | _]))    nothing matches: no change, no error
//   !pick: seen/1 = [f([1,3]), f([1,2])]; f([1,3]): B = 3 < 3 fails;
//          f([1,2]): A = 1, B = 2                   -> 12
// Expected stdout:
//   new f([1,2])
//   new f([1,3])
//   12
!go.
+seen(S) <- .print("new ", S).
+!go <-
    +seen(f([1, 2]));
    +seen(f([1, 2]));
    +seen(f([1, 3]));
    -seen(f([9 | _]));
    !pick.
+!pick : seen(f([A, B])) & B < 3 <- .print(A, B).
+!pick <- .print("none").
