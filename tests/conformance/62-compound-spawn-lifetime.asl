// Structures handed to '!!g' outlive the poster: +!main binds X and Y,
// posts two '!!show' events and ends before either is handled; each new
// intention receives its own copy and they interleave.
// features: print, constraint, concurrency, compound-binding
// tight: intention_stack_depth intentions
//
// Derivation. Q is the intention queue.
//   cycle 1: event +!main -> M. M: X = p(1, [a, b])
//   cycle 2: M: Y = [X, q] = [p(1,[a,b]),q]
//   cycle 3: M: !!show(X) posts E1
//   cycle 4: event E1 -> S1, Q = [M, S1]. M: !!show(Y) posts E2, M ends;
//            Q = [S1]
//   cycle 5: event E2 -> S2, Q = [S1, S2]. S1           -> p(1,[a,b])
//   cycle 6: S2                                         -> [p(1,[a,b]),q]
//   cycle 7: S1                                         -> done(p(1,[a,b]))
//   cycle 8: S2                                         -> done([p(1,[a,b]),q])
// Bounds reached: 1 frame per intention, 2 intentions.
// Expected stdout:
//   p(1,[a,b])
//   [p(1,[a,b]),q]
//   done(p(1,[a,b]))
//   done([p(1,[a,b]),q])
!main.
+!main <- X = p(1, [a, b]); Y = [X, q]; !!show(X); !!show(Y).
+!show(T) <- .print(T); .print(done(T)).
