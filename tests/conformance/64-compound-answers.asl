// A subgoal's answer carries a structure or list that the plan got from
// the beliefs ('?store(X)' binds the trigger's own variable), through a
// further subgoal that takes a stored list apart, and from a '-!get'
// failure plan (when it ends, its trigger is unified with the caller's
// goal as well).
// features: print, beliefs, test-goal, subgoal, goal-bindings, failure, compound-binding
// tight: intention_stack_depth intentions events beliefs
//
// Derivation (one intention; store/1 raises no event):
//   !get(L)      ?store(X): X = [1,2,3,f(4,5),"six"]; the answer binds L
//                (a string keeps its quotes inside a list)
//                                            -> [1,2,3,f(4,5),"six"]
//   !get2(M)     !get3(Y) (not a tail call: another goal; 3 frames):
//                ?store([_ | Z]): Z = [2,3,f(4,5),"six"]; the answers
//                bind Y, then M          -> [2,3,f(4,5),"six"]
//   !fix(N)      .fail: -!fix(N) runs on top (3 frames), binds its
//                trigger's X = [a,g([b])]; when it ends the caller's
//                goal gets the binding: N = [a,g([b])]
//                                            -> [a,g([b])]
// Expected stdout:
//   [1,2,3,f(4,5),"six"]
//   [2,3,f(4,5),"six"]
//   [a,g([b])]
store([1, 2, 3, f(4, 5), "six"]).
!main.
+!main <-
    !get(L);
    .print(L);
    !get2(M);
    .print(M);
    !fix(N);
    .print(N).
+!get(X) <- ?store(X).
+!get2(Y) <- !get3(Y).
+!get3(Z) <- ?store([_ | Z]).
+!fix(_) <- .fail.
-!fix(X) <- X = [a, g([b])].
