// .wait for an event with a time limit, as Jason 3.3.2 runs it
// (jason.stdlib.wait): with two arguments the intention fails when the
// time is up (the goal's -!g plan handles it); with a third, it goes on
// and the third is unified with the milliseconds it waited, also when the
// event comes first. Recorded from Jason (whose clock is the wall's: the
// case prints comparisons, not times).
// features: print, concurrency, library, failure
//
// Derivation:
//   t1: nothing adds `never`; after 50 ms the .wait fails   -> t1 failed
//   t2: the same with a third argument: it goes on, T >= 50 -> t2 elapsed ok
//   t3: !!late adds late(7) long before 5000 ms             -> t3 7, t3 early
// Expected stdout: the right-hand sides above, in order.
// tight: intentions
!start.
+!start <- !t1; !t2; !t3.
+!t1 <- .wait({+never}, 50); .print("not here").
-!t1 <- .print("t1 failed").
+!t2 <- .wait({+never(X)}, 50, T); if (T >= 50) { .print("t2 elapsed ok") } else { .print("t2 short ", T) }.
+!t3 <- !!late; .wait({+late(V)}, 5000, T); .print("t3 ", V); if (T < 5000) { .print("t3 early") }.
+!late <- +late(7).
