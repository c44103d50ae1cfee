// .random, math.random and .set_random_seed, as Jason 3.3.2 runs them
// (jason.stdlib.random, set_random_seed, jason.functions.Random): numbers
// in [0, 1) (math.random(N): in [0, N)), an element of a list, and the
// same numbers again after the same seed. Jason's java.util.Random gives
// other numbers than aslc's generator, so only ranges and repetition are
// printed. In a body .random(X, N) and .random(L, X, N) take the first of
// their N solutions (N = 0: unending); [] has no element and a negative N
// no solution, so both fail.
// features: print, subgoal, failure, if, functions, library, random
//
// Derivation:
//   seed 42, draw A and B; seed 42 again, draw C and D: A == C, B == D
//                                                -> the same seed gives the same numbers
//   !draw(20): twenty rounds of every form, each checked for its range;
//   nothing prints unless one is out of range    -> twenty draws in range
//   !empty: .random([], E) fails, -!empty runs   -> no element of []
//   .random(G, -1) has no solution: !go fails, -!go runs
//                                                -> a negative count gives no number
// Expected stdout: the four right-hand sides above, in order.
!go.
+!go <-
    .set_random_seed(42);
    .random(A);
    math.random(10) = B;
    .set_random_seed(42);
    .random(C);
    math.random(10) = D;
    if (A == C & B == D) { .print("the same seed gives the same numbers") };
    !draw(20);
    .print("twenty draws in range");
    !empty;
    .random(G, -1);
    .print("no number with a negative count: ", G).
+!draw(0).
+!draw(N) <-
    .random(X);
    if (X < 0 | X >= 1) { .print("out of range: ", X) };
    Y = math.random;
    if (Y < 0 | Y >= 1) { .print("out of range: ", Y) };
    Z = math.random(5);
    if (Z < 0 | Z >= 5) { .print("out of range: ", Z) };
    .random([a, b, c], E);
    if (E \== a & E \== b & E \== c) { .print("not a member: ", E) };
    .random(W, 3);
    if (W < 0 | W >= 1) { .print("out of range: ", W) };
    .random([x], F, 0);
    if (F \== x) { .print("not x: ", F) };
    !draw(N - 1).
+!empty <- .random([], E); .print("drew ", E).
-!empty <- .print("no element of []").
-!go <- .print("a negative count gives no number"); .stopMAS.
