// .drop_all_desires, as Jason 3.3.2 runs it (jason.stdlib.drop_all_desires): the intentions go and so do the queued events for goals, external ones too (the initial goals q(1), q(2)): only what is posted afterwards runs.
// The expected output is recorded from Jason.
// features: print, subgoal, intentions
//
seen(1).
!main.
!q(1).
!q(2).
+!main <- .drop_all_desires; .print(dropped); !!q(9); .print(main_end).
+!q(N) <- .print(q(N), a); .print(q(N), b).
+seen(N) <- .print(seen(N)).
