// .count(Q, N) in plan bodies, as Jason 3.3.2 runs it (jason.stdlib.count:
// N unifies with the number of solutions of the query's
// logicalConsequence): beliefs with a pattern, a conjunction with a
// relation, a rule, none, a bound N that holds and one that fails, a
// count after +a.
// features: print, subgoal, failure, library, rules, belief-change
//
// Derivation:
//   a(_): 30, 20, 10                                        -> a: 3
//   b(_, x): b(1, x), b(3, x)                               -> b x: 2
//   a(X) & X > 15: 30, 20                                   -> conjunction: 2
//   big(_): the rule's solutions, 30 and 20                 -> rule: 2
//   z(_): no such belief                                    -> none: 0
//   .count(a(_), 3) holds                                   -> 3 holds
//   +a(5): four                                             -> after +a: 4
//   !wrong: .count(a(_), 2) fails, -!wrong runs             -> a wrong count fails
// Expected stdout: the eight right-hand sides above, in order.
a(30).
a(20).
a(10).
b(1, x).
b(2, y).
b(3, x).
big(X) :- a(X) & X > 15.
!go.
+!go <-
    .count(a(_), N1);
    .print("a: ", N1);
    .count(b(_, x), N2);
    .print("b x: ", N2);
    .count(a(X) & X > 15, N3);
    .print("conjunction: ", N3);
    .count(big(_), N4);
    .print("rule: ", N4);
    .count(z(_), N5);
    .print("none: ", N5);
    .count(a(_), 3);
    .print("3 holds");
    +a(5);
    .count(a(_), N6);
    .print("after +a: ", N6);
    !wrong.
+!wrong <- .count(a(_), 2); .print("not reached").
-!wrong <- .print("a wrong count fails").
