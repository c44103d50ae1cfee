// A goal that no plan is relevant to fails when it is posted, as in Jason
// (which warns "Found a goal for which there is no relevant plan" and runs
// the rest): the initial goal !acme is dropped, and !nope(1) fails +!b,
// whose -!b plan handles the failure. aslc warns (no-relevant-plan) and
// compiles the program.
// features: print, subgoal, failure
//
// Derivation:
//   !acme: no plan; nothing is printed
//   +!b prints b1, then !nope(1) fails it      -> b1
//   -!b runs                                   -> b_failed
!acme.
!b.
+!b <- .print(b1); !nope(1); .print(never).
-!b <- .print(b_failed).
