// .wait takes its intention out of the run queue, but it stays alive: the
// intention bound counts it. Cycle by cycle (event step, then intention step):
//  1: !a is adopted (A); A runs .wait(100) and waits.   queue: -
//  2: !b is adopted (B); B prints.                       queue: B
//  3: B posts !c and waits for it.
//  4: !c's plan is pushed on B (2 frames); B runs .wait(50).
//  ...: both wait (the model lets each wake at any later cycle).
// At most 2 intentions (A waits while B runs), 2 queued events (the two
// initial goals), 2 frames (B: b, c).
// RAM: no variables, so a frame is 8 bytes; an intention 4 + 2 x 8 = 20,
// x2, plus the round-robin queue (4): 44; the events 2 x 8 = 16; the
// wake times, 8 bytes per intention: 16; agent state 32: 108 bytes.
// expect: intention_stack_depth = 2
// expect: intentions = 2
// expect: events = 2
// expect: ram_bytes = 108
// expect-no-warnings
!a.
!b.
+!a <- .wait(100); .print(a).
+!b <- .print(b); !c.
+!c <- .wait(50).
