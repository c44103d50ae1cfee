// '+?g' plans answer test goals with structures: a test goal no belief
// answers is posted to the plan; when the plan ends, its trigger under
// the plan's bindings is unified with the '?g', binding the caller's
// variables to structures and lists (also to parts the plan bound in its
// body).
// features: print, test-goal, test-goal-plan, constraint, compound-binding
// tight: intention_stack_depth intentions events
//
// Derivation (one intention; no belief where/1 or pair/2 exists):
//   ?where(P)            posted to +?where(p(1, [2, 3])): P = p(1,[2,3])
//                                                    -> p(1,[2,3])
//   ?pair(Q, [a | T])    the trigger pair(k(Z), [a, b, Z]) meets it;
//                        the body binds Z = g(c); the answer
//                        pair(k(g(c)), [a,b,g(c)]) gives Q = k(g(c)),
//                        T = [b,g(c)]                -> k(g(c)) [b,g(c)]
// Expected stdout:
//   p(1,[2,3])
//   k(g(c)) [b,g(c)]
!main.
+!main <-
    ?where(P);
    .print(P);
    ?pair(Q, [a | T]);
    .print(Q, " ", T).
+?where(p(1, [2, 3])).
+?pair(k(Z), [a, b, Z]) <- Z = g(c).
