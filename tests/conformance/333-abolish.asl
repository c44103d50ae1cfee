// .abolish(B) in a plan body, as Jason 3.3.2 runs it (jason.stdlib.abolish,
// Agent.abolish): every belief the pattern unifies with is removed
// (delBel, each a -b event with Intention.EmptyInt: an external event, so
// its plan runs as an intention of its own and the caller goes on).
// features: print, library, belief-change, belief-plans
//
// Derivation (one intention for !go; each -b event starts another, which
// the round-robin queue runs after the caller's next formula):
//   .abolish(c(_, x)): c(1, x) and c(3, x) go; no -c plan    -> c after abolishing x: [c(2,y)]
//   .abolish(b(_)): b(1), b(2), b(3) go, three events, one taken per
//     cycle, each starting an intention at the end of the queue: the
//     caller prints first, then it and the new intentions take turns
//     (-b(1), the caller's .count, -b(2), -b(3), the caller's .print)
//                                                           -> b abolished  -b(1)  -b(2)  -b(3)  b left: 0
//   .abolish(d(_)) finds nothing and holds                  -> nothing to abolish holds
//   +b(7) (its own plan: none), X = 7, .abolish(b(X))       -> -b(7)  b(7) abolished: 0
// Expected stdout: the ten right-hand sides above, in order, as recorded
// from Jason.
b(1).
b(2).
b(3).
c(1, x).
c(2, y).
c(3, x).
!go.
+!go <-
    .abolish(c(_, x));
    .findall(c(X, Y), c(X, Y), L1);
    .print("c after abolishing x: ", L1);
    .abolish(b(_));
    .print("b abolished");
    .count(b(_), N);
    .print("b left: ", N);
    .abolish(d(_));
    .print("nothing to abolish holds");
    +b(7);
    X = 7;
    .abolish(b(X));
    .count(b(_), M);
    .print("b(7) abolished: ", M).
-b(X) <- .print("-b(", X, ")").
