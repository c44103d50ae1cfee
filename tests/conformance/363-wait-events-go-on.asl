// While an intention waits in .wait, events are still handled and other
// intentions run, as in Jason 3.3.2 (jason.stdlib.wait: the intention is
// pending, not the agent). A belief added by the working intention raises
// its +count plan meanwhile.
// features: print, beliefs, belief-plans, concurrency, library, wait
//
// Derivation:
//   watch waits 200 ms at once
//   work adds count(1): its plan runs on work's intention
//                                              -> event for count 1
//   then count(2)                              -> event for count 2
//   work ends                                  -> work done
//   at 200 ms watch wakes, stops the MAS       -> the watcher wakes after the work
// Expected stdout: the four right-hand sides above, in order.
!watch.
!work.
+!watch <- .wait(200); .print("the watcher wakes after the work"); .stopMAS.
+!work <- +count(1); +count(2); .print("work done").
+count(N) <- .print("event for count ", N).
