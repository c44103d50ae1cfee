// .wait inside a while loop, beside an intention that waits between the
// loop's rounds: each wakes in its turn, as in Jason 3.3.2
// (jason.stdlib.wait). Events 100 ms apart, so the order is the same under
// Jason's wall clock and aslc's simulated one.
// features: print, while, beliefs, concurrency, library, wait
//
// Derivation (times in ms):
//   200  loop wakes, counter 0 -> 1        -> tick 1
//   300  other wakes                       -> between ticks 1 and 2
//   400  loop: counter 1 -> 2              -> tick 2
//   500  other                             -> between ticks 2 and 3
//   600  loop: counter 2 -> 3              -> tick 3
//        counter(3): the loop ends          -> loop done
// Expected stdout: the six right-hand sides above, in order.
counter(0).
!loop.
!other.
+!loop <-
    while (counter(C) & C < 3) {
        .wait(200);
        -+counter(C + 1);
        .print("tick ", C + 1)
    };
    .print("loop done");
    .stopMAS.
+!other <- .wait(300); .print("between ticks 1 and 2"); .wait(200); .print("between ticks 2 and 3").
