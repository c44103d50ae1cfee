// .findall(T, Q, L) in plan bodies, as Jason 3.3.2 runs it
// (jason.stdlib.findall: L unifies with the list of T under every solution
// of Q, from the query's logicalConsequence iterator, in its order): over
// beliefs, a rule, a conjunction with a relation, `not`, no solution
// (case 335: a bound third argument and variables bound before the call).
// features: print, compound-binding, library, rules
//
// Derivation (the belief base keeps source order):
//   a(X)                     30 then 20                     -> a: [30,20]
//   c(Y, X) over b(X, Y)                                    -> swapped: [c(2,1),c(4,3)]
//   a(X) & b(V1, V2) & V1 * V2 < X: for 30 the products 2, 12 (30 is not
//     below 30), for 20 the same                            -> conjunction: [r(30,1,2),r(30,3,4),r(20,1,2),r(20,3,4)]
//   c(X): c(100) is stated twice, one belief. Initial beliefs go in last
//     first, each to the front: c(100), then c(200) before it; the first
//     c(100) is held already                                -> one c(100): [200,100]
//   big(X): the first clause gives 30, the second 200, 100  -> rule: [30,200,100]
//   a(X) & not c(X)                                         -> negation: [30,20]
//   d(X): no belief                                         -> empty: []
// Expected stdout: the seven right-hand sides above, in order.
// Bounds: a holds 2, b 2, c 2; the widest list, the conjunction's, is
// 2 x 2 solutions of r(..) (4 cells, and its list cell) and [], 21 cells:
// within the 32 a term may take.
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
    .findall(X, a(X) & not c(X), L7);
    .print("negation: ", L7);
    .findall(X, d(X), L8);
    .print("empty: ", L8).
