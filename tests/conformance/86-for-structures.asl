// A 'for' loop whose variables hold structures and lists: each solution
// keeps the variables' rooms. Solutions are found when the loop starts, in
// belief-base order (initial beliefs in source order).
// features: print, for, beliefs, structures, lists
// tight: intention_stack_depth intentions events
//
// Derivation (one intention): for (at(P)): P = pos(1,2), then pos(3,4)
//                                                    -> pos(1,2), pos(3,4)
// for (path(L) & at(pos(X, _))): path([a,b]) with X = 1 and 3, then
// path([c]) with X = 1 and 3        -> [a,b] 1, [a,b] 3, [c] 1, [c] 3
// Expected stdout:
//   pos(1,2)
//   pos(3,4)
//   [a,b] 1
//   [a,b] 3
//   [c] 1
//   [c] 3
at(pos(1, 2)).
at(pos(3, 4)).
path([a, b]).
path([c]).
!main.
+!main <- for (at(P)) { .print(P) }; for (path(L) & at(pos(X, _))) { .print(L, " ", X) }.
