// Goal triggers with source annotations, as Jason 3.3.2 matches them: every
// goal event of an agent on its own (an initial goal, `!g`, `!!g`, and the
// -!g event of a failure) is annotated source(self), and a plan's trigger
// annotations must be a subset of the event's (Trigger and Literal
// subsumption). Recorded from Jason.
// features: print, concurrency, failure
//
// Derivation:
//   !g(1): the first plan's source(A) takes self, and N < 3  -> g 1 from self
//   !g(2): the same                                          -> g 2 from self
//   !g(3): N < 3 fails; the second plan's source(self) holds -> self 3
//   !!h: source(percept) is not self; source(S) takes self, in a new
//     intention that runs before the original goes on to !k -> h from self
//   !k fails; its -!k plan's source(W) takes self           -> k failed, source self
// Expected stdout: the right-hand sides above, in order.
// tight: events
!g(1).
+!g(N)[source(A)] : N < 3 <- .print("g ", N, " from ", A); !g(N + 1).
+!g(N)[source(self)] <- .print("self ", N); !!h; !k.
+!h[source(percept)] <- .print("never").
+!h[source(S)] <- .print("h from ", S).
+!k <- .fail.
-!k[source(W)] <- .print("k failed, source ", W).
