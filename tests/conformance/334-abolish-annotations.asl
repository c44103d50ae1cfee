// .abolish with annotations, as Jason 3.3.2 runs it (Agent.abolish): a
// belief goes whole when the pattern's annotations are a subset of its own
// (b(4) has source(self) too, from +b(4), and goes), and the -b event's
// literal is the removed belief with its annotations deleted (Jason's
// DefaultBeliefBase.remove deletes them from that very literal): a
// -b(X)[source(S)] plan never matches it, -b(X) does.
// features: print, library, belief-change, belief-plans, annotations
//
// Derivation:
//   +b(4): b(4) takes source(self) too (no +b plan)
//   .abolish(b(_)[source(other)]): b(3), b(4), b(5) go, in belief-base
//     order, three external events; the caller and their intentions take
//     turns (one event taken per cycle)    -> -b(3) without annotations
//   the caller: what is left                                -> left: [1,2]
//   the other two events                                    -> -b(4) ...  -b(5) ...
//   the caller: both left are from self                     -> from self: 2
//   .abolish(b(2)[x]): x is among b(2)'s annotations        -> -b(2) without annotations
//   the caller's last .print                                -> then: [1]
// Expected stdout: the seven lines recorded from Jason.
b(1).
b(2)[x].
b(3)[source(other)].
b(4)[source(other), y].
b(5)[source(other), source(third)].
!go.
+!go <-
    +b(4);
    .abolish(b(_)[source(other)]);
    .findall(X, b(X), L1);
    .print("left: ", L1);
    .count(b(_)[source(self)], N);
    .print("from self: ", N);
    .abolish(b(2)[x]);
    .findall(X, b(X), L2);
    .print("then: ", L2).
-b(X)[source(S)] <- .print("-b with a source ", X, " ", S).
-b(X) <- .print("-b(", X, ") without annotations").
