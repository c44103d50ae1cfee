// Recursion in rules is bounded: the solver's storage is sized for rules
// nested 8 deep (docs/bounds.md, kRuleDepth); a deeper proof stops the agent
// with a fault (exit status 3) instead of writing past its storage. Jason
// has no such limit and would go on to print "ten": this case checks the
// embedded profile's documented limit, not a Jason behaviour.
// features: print, beliefs, test-goal, rules
// expect-exit: 3
//
// Derivation. after(X, Y) needs one activation of after/2 per step from X
// to Y: ?after(0, 8) is proved by after(0, 8) .. after(6, 8) with clause 2
// and after(7, 8) with clause 1, 8 activations -> eight.
// ?after(0, 10) needs 10 (after(0, 10) .. after(9, 10)): the solver's
// stacks, sized for 8 (clause 2 keeps 3 variables per activation: 8 x 3
// cells), are full when after(8, 10) starts: ASLC_FAULT_STACK_FULL, the
// agent stops; "ten" is never printed.
// Expected stdout:
//   start
//   eight
next(0, 1). next(1, 2). next(2, 3). next(3, 4). next(4, 5).
next(5, 6). next(6, 7). next(7, 8). next(8, 9). next(9, 10).
after(X, Y) :- next(X, Y).
after(X, Y) :- next(X, Z) & after(Z, Y).
!main.
+!main <- .print(start); ?after(0, 8); .print(eight); ?after(0, 10); .print(ten).
