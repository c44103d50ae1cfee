// .my_name(X): X unifies with the agent's name (jason.stdlib.my_name: the
// name of the agent's architecture, here `ag`, the name the case runs
// under), in a body, a context, a rule and a condition.
// features: print, context, rule, failure, library
// name: ag
//
// Derivation:
//   .my_name(N) in a body binds N to the atom ag   -> I am ag
//   +!who : .my_name(bob) fails, : .my_name(ag)    -> plan for ag
//   rule me(X) :- .my_name(X), then me(M) & M == ag -> rule says ag
//   if (.my_name(Me) & Me \== bob)                 -> not bob
//   .my_name(bob) in a body fails the plan          -> not bob: failed
//   then                                            -> done
me(X) :- .my_name(X).
!start.
+!start <-
    .my_name(N);
    .print("I am ", N);
    !who;
    ?me(M);
    if (M == ag) { .print("rule says ", M) };
    if (.my_name(Me) & Me \== bob) { .print("not bob") };
    !wrong;
    .print(done);
    .stopMAS.
+!who : .my_name(bob) <- .print("plan for bob").
+!who : .my_name(ag) <- .print("plan for ag").
+!wrong <- .my_name(bob); .print("never").
-!wrong <- .print("not bob: failed").
