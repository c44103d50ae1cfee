// Structures passed through '!!g' (a new intention whose trigger takes the
// structure apart) and through a failure: the '-!risky(q(R, S))' plan's
// trigger receives the structure of the goal that failed.
// features: print, subgoal, concurrency, failure, compound-binding
// tight: intention_stack_depth intentions
//
// Derivation. Q is the intention queue.
//   cycle 1: event +!main -> M, Q = [M]. M: !!show(p(1, [a, b])) posts an
//            external event; M goes on, Q = [M]
//   cycle 2: event +!show -> new intention S: N = 1, H = a, T = [b];
//            Q = [M, S]. M: .print(m1)                     -> m1
//   cycle 3: S prints                                     -> show 1 a [b]
//   cycle 4: M: !risky(q(r(2), "s")) posts, M waits, Q = [S]
//   cycle 5: event +!risky pushed on M: R = r(2), S = "s", Q = [S, M].
//            S: .print(s2); S ends                         -> s2
//   cycle 6: M prints                                      -> risky r(2)
//   cycle 7: M: .fail: -!risky(q(r(2),"s")) posted on M
//   cycle 8: -!risky plan pushed on M (3 frames): R = r(2), S = "s";
//            a string prints bare at the top level, quoted inside q(..)
//                                             -> recover r(2) s q(r(2),"s")
//            the plan ends, risky's frames are dropped
//   cycle 9: M continues after '!risky'                    -> m2
// Bounds reached: 3 frames, 2 intentions.
// Expected stdout:
//   m1
//   show 1 a [b]
//   s2
//   risky r(2)
//   recover r(2) s q(r(2),"s")
//   m2
!main.
+!main <-
    !!show(p(1, [a, b]));
    .print(m1);
    !risky(q(r(2), "s"));
    .print(m2).
+!show(p(N, [H | T])) <- .print("show ", N, " ", H, " ", T); .print(s2).
+!risky(q(R, S)) <- .print("risky ", R); .fail.
-!risky(q(R, S)) <- .print("recover ", R, " ", S, " ", q(R, S)).
