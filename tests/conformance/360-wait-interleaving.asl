// .wait(ms) suspends only its intention, as Jason 3.3.2 does
// (jason.stdlib.wait: the intention becomes pending, a timer resumes it at
// the start of a later cycle, the .wait then succeeds); the other
// intention goes on and waits on its own. A .wait that is the last formula
// of a subgoal's plan ends the plan when it wakes. A float time is Java's
// (long) of it (200.7 waits 200 ms). Events 100 ms apart or more, so the
// order is the same under Jason's wall clock and aslc's simulated one.
// features: print, subgoal, concurrency, library, wait
//
// Derivation (times in ms from the start):
//   0    slow: prints, waits 300 (wakes at 300)  -> slow starts
//   0    fast: prints, waits 100                 -> fast starts
//   100  fast wakes                              -> fast after 100 ms
//   100  !pause(100): its plan waits 100, then ends; fast goes on at 200
//                                                -> fast after 200 ms
//   200  fast waits 200.7, that is 200 (to 400)
//   300  slow wakes                              -> slow after 300 ms
//   400  fast wakes, prints, stops the MAS       -> fast after 400 ms
// Expected stdout: the six right-hand sides above, in order.
!slow.
!fast.
+!slow <- .print("slow starts"); .wait(300); .print("slow after 300 ms").
+!fast <-
    .print("fast starts");
    .wait(100);
    .print("fast after 100 ms");
    !pause(100);
    .print("fast after 200 ms");
    .wait(200.7);
    .print("fast after 400 ms");
    .stopMAS.
+!pause(T) <- .wait(T).
