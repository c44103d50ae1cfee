// '-b(X)' that finds nothing to remove is no error and leaves X unbound;
// a later '=' then binds X to a list.
// features: print, beliefs, constraint, compound-binding
// tight: intention_stack_depth intentions events
//
// Derivation (one intention; b/1 starts as [b(1)], no plan is relevant to
// its changes):
//   -b(_)              removes b(1)
//   -b(X)              b/1 is empty: nothing removed, no failure, X
//                      stays unbound
//   X = [1, 2, 3]      binds X
//   .print(X)                                   -> [1,2,3]
// Expected stdout:
//   [1,2,3]
b(1).
!g.
+!g <- -b(_); -b(X); X = [1, 2, 3]; .print(X).
