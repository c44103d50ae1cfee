// .wait({+b(X)}) and .wait({-b(X)}) as Jason 3.3.2 runs them
// (jason.stdlib.wait: a listener on the events of the circumstance; an
// event whose trigger unifies with the waited one binds the plan's
// variables and resumes the intention at the start of the next cycle,
// whether a plan is relevant to the event or not). Recorded from Jason.
// features: print, concurrency, library
//
// Derivation (one intention step per cycle, round robin; !!waiter,
// !!second and !!other start three intentions in that order):
//   waiter prints, then waits for +b(X); second waits for +b(7);
//   other prints "adding" and adds b(5): waiter wakes with X = 5 (second's
//   b(7) does not unify) and, back in the queue, runs before other's next
//   formula                                                 -> waiting, adding, got 5, added
//   waiter waits for -b(Y); other removes b(5)              -> removed 5, removing
//   waiter waits for +c(1, Z) (with a time limit it does not reach);
//   c(2, a) does not unify, c(1, b) does                    -> c b
//   other adds b(7): second wakes; waiter waits for +d(Q); other adds d(4):
//   waiter wakes, and the +d plan runs as an intention of its own, after it
//                                                           -> second got 7, waiter d 4, plan d 4
//   other's last formula                                    -> done
// Expected stdout: the right-hand sides above, in order.
// tight: events
!start.
+!start <- !!waiter; !!second; !!other.
+!waiter <- .print("waiting"); .wait({+b(X)}); .print("got ", X);
   .wait({-b(Y)}); .print("removed ", Y);
   .wait({+c(1, Z)}, 5000); .print("c ", Z);
   .wait({+d(Q)}); .print("waiter d ", Q).
+!second <- .wait({+b(7)}); .print("second got 7").
+!other <- .print("adding"); +b(5); .print("added"); -b(5); .print("removing");
   +c(2, a); +c(1, b); +b(7); +d(4); .print("done").
+d(X) <- .print("plan d ", X).
