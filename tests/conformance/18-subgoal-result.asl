// A subgoal returns values through its arguments: when the plan for
// '!double(4, R)' ends, its trigger (with the plan's bindings applied) is
// unified with the '!double(4, R)' of the caller, so R is bound there
// (Jason unifies the finished goal with the formula that posted it).
// A structure handed back is in 44-subgoal-result-structure.
// features: print, arith, constraint, subgoal, goal-bindings
// tight: intention_stack_depth intentions events beliefs
//
// Derivation (one intention):
//   !double(4, R): the plan +!double(X, Y) runs with X = 4, binds Y = 8;
//                  when it ends, double(4, R) = double(4, 8): R = 8
//   .print(R)                                     -> 8
//   !double(R, S): X = 8, Y = 16: S = 16
//   .print(S)                                     -> 16
//   !outer(T): +!outer(Z) calls !double(3, Z) as its last formula (another
//              predicate: no tail call, so its frame waits): Z = 6; then
//              outer(Z) = outer(6) ends: T = 6
//   .print(T)                                     -> 6
// Expected stdout:
//   8
//   16
//   6
!main.
+!main <-
    !double(4, R);
    .print(R);
    !double(R, S);
    .print(S);
    !outer(T);
    .print(T).
+!double(X, Y) <- Y = X * 2.
+!outer(Z) <- !double(3, Z).
