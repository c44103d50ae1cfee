// .drop_all_intentions, as Jason 3.3.2 runs it (jason.stdlib.drop_all_intentions): the intentions x(1)..x(3), one of them waiting in its subgoal y, are dropped without any failure plan; the one that asks goes on.
// The expected output is recorded from Jason.
// features: print, subgoal, intentions
//
!main.
+!main <- !!x(1); !!x(2); !!x(3); !!x(4); .drop_all_intentions; .print(dropped); !!x(9); .print(main_end).
+!x(N) <- .print(x(N), a); !y(N); .print(x(N), b).
+!y(N) <- .print(y(N)).
