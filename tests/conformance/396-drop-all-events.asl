// .drop_all_events, as Jason 3.3.2 runs it (jason.stdlib.drop_all_events): every queued event goes (the initial goal q(2), not yet selected) but no intention: q(1), started the cycle before, goes on (with .drop_all_intentions q(1) would go and q(2) run; with .drop_all_desires both would go).
// The expected output is recorded from Jason.
// features: print, subgoal, intentions
//
!main.
!q(1).
!q(2).
+!main <- .print(m1); .drop_all_events; .print(dropped); !!q(9); .print(main_end).
+!q(N) <- .print(q(N), a); .print(q(N), b).
