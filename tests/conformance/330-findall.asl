// .findall(T, Q, L) in plan bodies, as Jason 3.3.2 runs it
// (jason.stdlib.findall: L unifies with the list of T under every solution
// of Q, from the query's logicalConsequence iterator, in its order): over
// beliefs, a rule, a conjunction with a relation, `|`, `not`, no solution,
// a variable bound before the call and a bound third argument.
// features: print, subgoal, failure, compound-binding, library, rules, belief-change
//
// Derivation (the belief base keeps source order; a +a goes to the front):
//   a(X)                     30 then 20                     -> a: [30,20]
//   c(Y, X) over b(X, Y)                                    -> swapped: [c(2,1),c(4,3)]
//   a(X) & b(V1, V2) & V1 * V2 < X: for 30 the products 2, 12 (30 is not
//     below 30), for 20 the same                            -> conjunction: [r(30,1,2),r(30,3,4),r(20,1,2),r(20,3,4)]
//   c(X): c(100) is stated twice, one belief. Initial beliefs go in last
//     first, each to the front: c(100), then c(200) before it; the first
//     c(100) is held already                                -> one c(100): [200,100]
//   big(X): the first clause gives 30, the second 200, 100  -> rule: [30,200,100]
//   a(X) | c(X): the left's solutions, then the right's     -> disjunction: [30,20,200,100]
//   a(X) & not c(X)                                         -> negation: [30,20]
//   d(X): no belief                                         -> empty: []
//   after +a(10), newest first                              -> newest first: [10,30,20]
//   a bound [F | _] unifies with [1,3]                      -> first of a pattern: 1
//   a(X) & X > 100 has none, [] unifies with []             -> bound to []: holds
//   N = 20 before the call: p(N, X) under each solution     -> bound before: [p(20,1),p(20,3)]
//   !bound_wrong: [10,30,20] does not unify with [1, 2], the plan fails
//                                                           -> a bound list that does not unify fails
// Expected stdout: the thirteen right-hand sides above, in order.
// Bounds: a holds 3 (two initial, one +a), b 2, c 2; the widest list, the
// conjunction's, is 3 x 2 solutions of r(..) (4 cells, and its list cell)
// and [], 31 cells: within the 32 a term may take.
a(30).
a(20).
b(1, 2).
b(3, 4).
c(100).
c(200).
c(100).
big(X) :- a(X) & X > 25.
big(X) :- c(X).
!go.
+!go <-
    .findall(X, a(X), L1);
    .print("a: ", L1);
    .findall(c(Y, X), b(X, Y), L2);
    .print("swapped: ", L2);
    .findall(r(X, V1, V2), (a(X) & b(V1, V2) & V1 * V2 < X), L3);
    .print("conjunction: ", L3);
    .findall(X, c(X), L4);
    .print("one c(100): ", L4);
    .findall(X, big(X), L5);
    .print("rule: ", L5);
    .findall(X, a(X) | c(X), L6);
    .print("disjunction: ", L6);
    .findall(X, a(X) & not c(X), L7);
    .print("negation: ", L7);
    .findall(X, d(X), L8);
    .print("empty: ", L8);
    +a(10);
    .findall(X, a(X), L9);
    .print("newest first: ", L9);
    .findall(X, b(X, _), [F | _]);
    .print("first of a pattern: ", F);
    .findall(X, a(X) & X > 100, []);
    .print("bound to []: holds");
    N = 20;
    .findall(p(N, X), b(X, _), L10);
    .print("bound before: ", L10);
    !bound_wrong.
+!bound_wrong <- .findall(X, a(X), [1, 2]); .print("not reached").
-!bound_wrong <- .print("a bound list that does not unify fails").
