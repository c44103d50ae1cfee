// Rules whose clause heads are structures answer a plan's queries: facts
// holding structures, a rule 'next(p(X, Y), p(X2, Y))' whose answer is
// built from the query's pieces, a rule that backtracks over facts
// holding structures (the clause variables here only meet atomic values),
// and a rule with a structure head in a context.
// features: print, beliefs, test-goal, context, subgoal, rules, arith, compound-binding
// tight: intention_stack_depth intentions events beliefs
//
// Derivation (one intention; the facts raise no events):
//   ?edge(b, E)             E = p(3,[4])                    -> p(3,[4])
//   ?next(p(1, 2), Q)       X = 1, Y = 2, X2 = 2: Q = p(2,2) -> p(2,2)
//   ?far(W, F)              edge(a, p(1,2)): X = 1, 1 > 2 fails;
//                           edge(b, p(3,[4])): X = 3 > 2: the answer is
//                           far(b, q(3)): W = b, F = q(3)    -> b q(3)
//   !check: next(p(0, z), p(A, B)) gives A = 1, B = z        -> 1 z
// Expected stdout:
//   p(3,[4])
//   p(2,2)
//   b q(3)
//   1 z
edge(a, p(1, 2)).
edge(b, p(3, [4])).
next(p(X, Y), p(X2, Y)) :- X2 = X + 1.
far(N, q(X)) :- edge(N, p(X, _)) & X > 2.
!go.
+!go <-
    ?edge(b, E);
    .print(E);
    ?next(p(1, 2), Q);
    .print(Q);
    ?far(W, F);
    .print(W, " ", F);
    !check.
+!check : next(p(0, z), p(A, B)) <- .print(A, " ", B).
+!check <- .print("no").
