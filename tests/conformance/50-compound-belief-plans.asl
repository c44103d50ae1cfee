// Belief-triggered plans receiving structures: initial beliefs pos(p(..))
// raise +pos events (reverse source order) whose plan takes the structure
// apart in its trigger '+pos(p(X, Y))'; a body '+pos(p(3, q(4)))' is
// handled on the same intention; '-pos(p(1, Z))' removes the first
// matching belief, binds Z, and its -pos event hands the whole structure to
// '-pos(P)'.
// features: print, beliefs, belief-plans, concurrency, compound-binding
// tight: intention_stack_depth intentions
//
// Derivation. Initial events: +pos(p(5,[6,7])), +pos(p(1,2)) (reverse
// source order), then +!go. pos/1 starts as [p(1,2), p(5,[6,7])].
//   cycle 1: event +pos(p(5,[6,7])) -> new intention A: X = 5, Y = [6,7];
//            A prints and ends                     -> added 5 [6,7]
//   cycle 2: event +pos(p(1,2)) -> new intention B  -> added 1 2
//   cycle 3: event +!go -> G. G: +pos(p(3, q(4))) adds it (front of
//            pos/1), the event is queued on G, G waits
//   cycle 4: +pos plan pushed on G (2 frames)       -> added 3 q(4)
//   cycle 5: G: -pos(p(1, Z)): pos/1 is [p(3,q(4)), p(1,2), p(5,[6,7])],
//            the first match is p(1,2): removed, Z = 2; G waits
//   cycle 6: -pos plan pushed on G: P = p(1,2)      -> removed p(1,2)
//   cycle 7: G: .print(Z)                           -> 2
//   cycle 8: G: ?pos(p(_, W)): newest is p(3,q(4)), W = q(4)
//   cycle 9: G: .print(W)                           -> q(4)
// Bounds reached: 2 frames, 1 intention at a time.
// Expected stdout:
//   added 5 [6,7]
//   added 1 2
//   added 3 q(4)
//   removed p(1,2)
//   2
//   q(4)
pos(p(1, 2)).
pos(p(5, [6, 7])).
!go.
+pos(p(X, Y)) <- .print("added ", X, " ", Y).
-pos(P) <- .print("removed ", P).
+!go <-
    +pos(p(3, q(4)));
    -pos(p(1, Z));
    .print(Z);
    ?pos(p(_, W));
    .print(W).
