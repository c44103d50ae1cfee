// Lists walked by tail recursion: a trigger takes the list apart
// ('[H | T]') and the last formula posts the rest. Every poster passes the
// list ground, so that '!' is a tail call and each walk keeps one frame
// above '+!main'. A belief holds a structure that a context takes apart.
// features: print, arith, context, subgoal, tail-recursion, compound-binding
// tight: intention_stack_depth intentions events beliefs
//
// Derivation (one intention, one formula per cycle; Jason prints a string
// bare at the top level and lists without spaces):
//   !sum([1, 2, 3], 0)   plan 2 with H = 1, T = [2,3], S = 0 posts
//                        !sum([2,3], 1), then !sum([3], 3), !sum([], 6):
//                        plan 1 prints                        -> sum 6
//   !walk([a, f(b), [c]])  prints each element and walks the rest
//                                                             -> a, f(b), [c]
//                        !walk([]) takes the empty plan
//   !where               pos(p(1, 2)) gives X = 1, Y = 2      -> 3
// Bounds: main + one walking frame = 2 frames, 1 intention, 1 event, 1 belief.
// Expected stdout:
//   sum 6
//   a
//   f(b)
//   [c]
//   3
pos(p(1, 2)).
!main.
+!main <- !sum([1, 2, 3], 0); !walk([a, f(b), [c]]); !where.
+!sum([], S) <- .print("sum ", S).
+!sum([H | T], S) <- !sum(T, S + H).
+!walk([]).
+!walk([E | Rest]) <- .print(E); !walk(Rest).
+!where : pos(p(X, Y)) <- .print(X + Y).
