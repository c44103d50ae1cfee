// codegen.out-parameters: out parameters of actions and user internal
// actions (out-parameters.asi), run in out-parameters-env.c. One intention,
// each goal posted as the last formula of a plan, so the lines come in
// this order. The expected output, from the C code and Jason's semantics
// (an out argument unifies with the value the call wrote):
//   measure: read_distance gives 40, then 25; mylib.dist(40, 25, Gap)
//            binds Gap = |40 - 25| = 15                     -> gap 15
//            lookup("sensor", N): 6 characters             -> length 6
//            scale(0.75, S): 0.75 * 2 = 1.5                 -> scaled 1.5
//   check(25): read_distance gives 7; mylib.dist(25, 7, 18): the value
//            written, 18, equals the constant 18: it holds -> third 7 is 18 from 25
//   again:   mylib.dist(1, 5, 3) writes 4, which is not 3: the internal
//            action fails and -!again runs                 -> dist(1, 5) is not 3
//   bound:   X = 4; mylib.dist(10, 6, X) writes 4 = X       -> bound 4
//   exhausted: read_distance(_) takes the last reading (12); the next
//            read_distance fails (C returns false), -!exhausted runs
//                                                           -> no more readings
// With --env stub every call succeeds and writes 0: gap 0, length 0,
// scaled 0; then mylib.dist(0, 0, 18) fails and, with no -!check plan,
// the intention is dropped.
!measure.
+!measure <- read_distance(D1); read_distance(D2); mylib.dist(D1, D2, Gap); .print("gap ", Gap);
    lookup("sensor", N); .print("length ", N); scale(0.75, S); .print("scaled ", S); !check(D2).
+!check(D) <- read_distance(D3); mylib.dist(D, D3, 18); .print("third ", D3, " is 18 from ", D); !again.
+!again <- mylib.dist(1, 5, 3); .print("not reached").
-!again <- .print("dist(1, 5) is not 3"); !bound.
+!bound <- X = 4; mylib.dist(10, 6, X); .print("bound ", X); !exhausted.
+!exhausted <- read_distance(_); read_distance(D); .print("unexpected ", D).
-!exhausted <- .print("no more readings").
