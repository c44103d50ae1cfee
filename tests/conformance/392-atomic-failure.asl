// An atomic intention that fails stays atomic while its -!g plan runs (the
// failure event carries the intention, which still holds the atomic plan:
// Jason's Circumstance.addEvent makes such an event the atomic one); a
// non-atomic plan started by a belief the atomic one adds waits until it
// has finished. From TransitionSystem.applySelEv/applySelInt.
// features: print, subgoal, atomic, failure, belief-update
//
// Derivation (one event and one formula per cycle):
//   cycle 1: !w starts W, which prints w1
//   cycle 2: !f starts F (atomic), which prints f1
//   F adds seen: the +seen event is F's own, selected first; its plan
//   (not atomic) runs on F, still atomic below it       -> seen1
//   F fails: -!f runs on F before W can go on            -> f failed, f handled
//   F is done: W goes on                                 -> w2, w3
//   !!n from W: a new atomic intention N runs its two    -> n1, n2
//   formulas before W's last two                         -> w4, w5
!w.
!f.
+!w <- .print(w1); .print(w2); .print(w3); !!n; .print(w4); .print(w5).
@ff[atomic] +!f <- .print(f1); +seen; .fail; .print(never).
-!f <- .print("f failed"); .print("f handled").
+seen <- .print(seen1).
@nn[atomic] +!n <- .print(n1); .print(n2).
