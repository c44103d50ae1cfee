// .findall(T, Q, L) with a bound or partly bound third argument and with
// variables bound before the call, as Jason 3.3.2 runs it
// (jason.stdlib.findall ends with un.unifies(args[2], list)).
// features: print, subgoal, failure, compound-binding, library, belief-change
//
// Derivation (a +a goes to the front of the belief base):
//   after +a(10), newest first                              -> newest first: [10,30,20]
//   a bound [F | _] unifies with [1,3]                      -> first of a pattern: 1
//   a(X) & X > 100 has none, [] unifies with []             -> bound to []: holds
//   N = 20 before the call: p(N, X) under each solution     -> bound before: [p(20,1),p(20,3)]
//   !bound_wrong: [10,30,20] does not unify with [1, 2], the plan fails
//                                                           -> a bound list that does not unify fails
// Expected stdout: the five right-hand sides above, in order.
a(30).
a(20).
b(1, 2).
b(3, 4).
!go.
+!go <-
    +a(10);
    .findall(X, a(X), L1);
    .print("newest first: ", L1);
    .findall(X, b(X, _), [F | _]);
    .print("first of a pattern: ", F);
    .findall(X, a(X) & X > 100, []);
    .print("bound to []: holds");
    N = 20;
    .findall(p(N, X), b(X, _), L2);
    .print("bound before: ", L2);
    !bound_wrong.
+!bound_wrong <- .findall(X, a(X), [1, 2]); .print("not reached").
-!bound_wrong <- .print("a bound list that does not unify fails").
