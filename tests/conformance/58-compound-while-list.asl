// A while loop consumes a list stored in a belief: each test of the
// condition 'l([H | T])' binds H and T afresh (Jason restores the plan's
// bindings from before the loop at every test), H taking elements of
// different shapes; '-+l(T)' stores the rest; the loop ends when l([])
// no longer matches '[H | T]'.
// features: print, beliefs, test-goal, while, compound-binding
// tight: intention_stack_depth intentions events beliefs
//
// Derivation (one intention; no plan is relevant to l/1 changes):
//   test 1: l([1, [2], f(3)]): H = 1, T = [[2],f(3)]     -> 1
//           -+l(T): l([[2],f(3)])
//   test 2: H = [2], T = [f(3)]                          -> [2]
//   test 3: H = f(3), T = []                             -> f(3)
//   test 4: l([]) does not match [H | T]: the loop ends
//   ?l(E): E = []                                        -> rest []
// Expected stdout:
//   1
//   [2]
//   f(3)
//   rest []
l([1, [2], f(3)]).
!go.
+!go <-
    while (l([H | T])) {
        .print(H);
        -+l(T)
    };
    ?l(E);
    .print("rest ", E).
