// .drop_all_intentions, as Jason 3.3.2 runs it (jason.stdlib.drop_all_intentions): every intention but the one that asks, with the events they wait in, goes; external events stay (the initial +seen(1) plan ran first; the initial goals q(1), q(2) are still queued and start afterwards).
// The expected output is recorded from Jason.
// features: print, subgoal, intentions
//
seen(1).
!main.
!q(1).
!q(2).
+!main <- .drop_all_intentions; .print(dropped); !!q(9); .print(main_end).
+!q(N) <- .print(q(N), a); .print(q(N), b).
+seen(N) <- .print(seen(N)).
