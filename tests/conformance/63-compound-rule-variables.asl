// Rule clause variables bound to structures and lists: 'far(N, P)' binds
// its clause variable P to a fact's structure and takes it apart with '=';
// 'next(p(X, Y), ..)' gets Y bound to a list by the query; 'both(L)'
// builds a list in a clause variable from two facts.
// features: print, beliefs, test-goal, rules, arith, compound-binding
// tight: intention_stack_depth intentions events beliefs
//
// Derivation (one intention; the facts raise no events):
//   ?far(W, F)           edge(a, p(1,2)): P = p(1,2), X = 1, 1 > 2 fails;
//                        edge(b, p(3,[4])): P = p(3,[4]), X = 3 > 2:
//                        W = b, F = p(3,[4])              -> b p(3,[4])
//   ?next(p(5, [a]), R)  X = 5, Y = [a], X2 = 6: R = p(6,[a])
//                                                         -> p(6,[a])
//   ?both(L)             edge(a, A) gives A = p(1,2), edge(b, B) gives
//                        B = p(3,[4]); L = [p(1,2),p(3,[4])]
//                                                         -> [p(1,2),p(3,[4])]
// Expected stdout:
//   b p(3,[4])
//   p(6,[a])
//   [p(1,2),p(3,[4])]
edge(a, p(1, 2)).
edge(b, p(3, [4])).
far(N, P) :- edge(N, P) & P = p(X, _) & X > 2.
next(p(X, Y), p(X2, Y)) :- X2 = X + 1.
both([A, B]) :- edge(a, A) & edge(b, B).
!go.
+!go <-
    ?far(W, F);
    .print(W, " ", F);
    ?next(p(5, [a]), R);
    .print(R);
    ?both(L);
    .print(L).
