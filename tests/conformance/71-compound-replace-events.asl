// '-+pos(..)' replacing a stored structure: the removal half's -pos event
// (external: a new intention) carries the old structure to '-pos(P)', the
// addition half's +pos event (on the posting intention) carries the new
// one to '+pos(p(X, L))'.
// features: print, beliefs, belief-plans, concurrency, compound-binding
// tight: intention_stack_depth intentions events beliefs
//
// Derivation. Initial events [+pos(p(1,[a,b])), +!go].
//   cycle 1: event +pos(p(1,[a,b])) -> new intention I; X = 1,
//            L = [a,b]; I prints and ends             -> new 1[a,b]
//   cycle 2: event +!go -> G. G: -+pos(p(2, [c, f("d")])) removes
//            pos(p(1,[a,b])) (-pos queued, external) and adds
//            pos(p(2,[c,f("d")])) (+pos queued on G); G waits
//   cycle 3: event -pos(p(1,[a,b])) -> new intention D, Q = [D]
//            D: P = p(1,[a,b])                         -> gone p(1,[a,b])
//   cycle 4: event +pos: plan pushed on G (2 frames); G prints; a string
//            keeps its quotes inside a term            -> new 2[c,f("d")]
//   cycle 5: G: .print(g1)                            -> g1
// Bounds reached: 2 events (after cycle 2), 2 intentions (G and D in
// cycle 3), 2 frames, 1 belief.
// Expected stdout:
//   new 1[a,b]
//   gone p(1,[a,b])
//   new 2[c,f("d")]
//   g1
pos(p(1, [a, b])).
!go.
-pos(P) <- .print("gone ", P).
+pos(p(X, L)) <- .print("new ", X, L).
+!go <- -+pos(p(2, [c, f("d")])); .print(g1).
