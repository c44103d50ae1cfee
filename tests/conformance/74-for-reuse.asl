// A 'for' loop unbinds its variables when it ends (Jason restores the
// bindings from before the loop), so a later loop over the same variable
// finds every solution again; a loop inside a loop sees the outer loop's
// binding of its variable.
// features: print, beliefs, for
// tight: intention_stack_depth intentions
//
// Derivation (one intention; c/1 holds c(1), c(2) in source order):
//   for (c(X)) { for (c(Y)) { .print(X, Y) } }    -> 11, 12, 21, 22
//   for (c(X)) { .print(X) }    X is unbound again -> 1, 2
// Expected stdout:
//   11
//   12
//   21
//   22
//   1
//   2
c(1).
c(2).
!go.
+!go <- for (c(X)) { for (c(Y)) { .print(X, Y) } }; for (c(X)) { .print(X) }.
