// Atomic plans (a plan labelled with the annotation `atomic`): while an
// intention runs one, no other intention runs and no event is selected
// (jason.asSemantics.TransitionSystem: applySelEv skips event selection
// while there is an atomic intention, applySelInt selects it first, and an
// event the atomic intention posts is selected before the queued ones).
// features: print, subgoal, atomic, belief-update
//
// Derivation (Jason's cycle: one event, one formula per cycle):
//   cycle 1: !a starts A                                  -> a1
//   cycle 2: !b starts B, atomic, which runs at once      -> b1
//   B adds x: its +x event (B's own) goes first, and the
//   +x plan runs on B, still atomic                       -> x1
//   B goes on; !sub on B, atomic too                      -> b2, s1, s2, b3
//   B is done: A goes on                                  -> a2, c1
//   !!d: a new intention D, atomic, runs both formulas    -> d1, d2
//   before A's                                            -> c2, a3, a4
!a.
!b.
+!a <- .print(a1); .print(a2); !c; .print(a3); .print(a4).
@bb[atomic] +!b <- .print(b1); +x; .print(b2); !sub; .print(b3).
+!sub <- .print(s1); .print(s2).
+x <- .print(x1).
+!c <- .print(c1); !!d; .print(c2).
@dd[atomic] +!d <- .print(d1); .print(d2).
