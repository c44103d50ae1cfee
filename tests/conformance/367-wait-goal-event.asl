// .wait({+!g(X)}) as Jason 3.3.2 runs it (jason.stdlib.wait: the listener
// sees every event added to the circumstance, a goal posted by `!g` or
// `!!g` among them; its trigger unifies with the waited one and the
// intention resumes at the start of the next cycle). Recorded from Jason.
// features: print, concurrency, library, failure
//
// Derivation (round robin, one formula per cycle):
//   waiter waits for +!job(X); poster prints, then posts !job(1) and waits
//   for it: waiter wakes with X = 1 and runs before the job's plan
//                                                   -> posting, job posted 1, doing 1
//   waiter waits again, for +!job(2) with a time limit and the time it took;
//   poster goes on, posts !!job(2) (a new intention) and prints
//                                                   -> after job 1, posted 2
//   the job's intention runs, then waiter, woken long before 5000 ms
//                                                   -> doing 2, second early
//   !unplanned(3) has no plan: its -!unplanned plan -> no plan for 3
// Expected stdout: the right-hand sides above, in order.
!start.
+!start <- !!waiter; !!poster.
+!waiter <- .wait({+!job(X)}); .print("job posted ", X); .wait({+!job(2)}, 5000, T); if (T < 5000) { .print("second early") }.
+!poster <- .print("posting"); !job(1); .print("after job 1"); !!job(2); .print("posted 2"); !unplanned(3).
+!job(N) <- .print("doing ", N).
-!unplanned(N) <- .print("no plan for ", N).
