// Intentions interleave while each builds structures in its own frame:
// three initial goals carry terms of different shapes in their events
// (queued together before the first cycle), and the plans bind, combine
// and print structures one formula at a time, round-robin.
// features: print, constraint, concurrency, compound-binding
// tight: intention_stack_depth intentions events beliefs
//
// Derivation. Initial events [+!run(p(1,[2])), +!run([a,"b"]), +!run(q)];
// R1, R2, R3 the intentions, Q the queue after each cycle:
//   cycle 1: event -> R1. R1: X = f(p(1,[2]))              Q = [R1]
//   cycle 2: event -> R2 (Q = [R1, R2]). R1: Y = [X, T]    Q = [R2, R1]
//   cycle 3: event -> R3 (Q = [R2, R1, R3]). R2: X = f([a,"b"])
//   cycle 4: R1: .print(Y)                -> [f(p(1,[2])),p(1,[2])]
//   cycle 5: R3: X = f(q)
//   cycle 6: R2: Y = [f([a,"b"]),[a,"b"]]
//   cycle 7: R1: .print(T); R1 ends       -> p(1,[2])
//   cycle 8: R3: Y = [f(q),q]
//   cycle 9: R2: .print(Y)                -> [f([a,"b"]),[a,"b"]]
//   cycle 10: R3: .print(Y)               -> [f(q),q]
//   cycle 11: R2: .print(T); a string keeps its quotes inside a list
//                                         -> [a,"b"]
//   cycle 12: R3: .print(T)               -> q
// Bounds reached: 3 events (before cycle 1), 3 intentions, 1 frame each.
// Expected stdout:
//   [f(p(1,[2])),p(1,[2])]
//   p(1,[2])
//   [f([a,"b"]),[a,"b"]]
//   [f(q),q]
//   [a,"b"]
//   q
!run(p(1, [2])).
!run([a, "b"]).
!run(q).
+!run(T) <- X = f(T); Y = [X, T]; .print(Y); .print(T).
