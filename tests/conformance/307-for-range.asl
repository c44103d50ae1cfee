// `for` loops over .range, as Jason 3.3.2 runs them: with its first
// argument unbound .range gives the values from the start to the end by
// the step (jason.stdlib.range: its iterator), each one iteration; N comes
// from the goal, and a second .range of the same query may take its
// bounds from the first. Recorded from Jason 3.3.2.
// features: print, for, library, subgoal
//
// Derivation (N = 3):
//   .range(I, 1, N)                    1, 2, 3                -> range 1, range 2, range 3
//   .range(J, 10, 1, -4)               10, 6, 2               -> down 10, down 6, down 2
//   .range(A, 1, 2) & .range(B, A, 2)  (1,1), (1,2), (2,2)    -> pair 11, pair 12, pair 22
//   .range(E, 5, 1)                    5 > 1: no value        -> (nothing), then done
!go(3).
+!go(N) <-
    for (.range(I, 1, N)) { .print("range ", I) };
    for (.range(J, 10, 1, -4)) { .print("down ", J) };
    for (.range(A, 1, 2) & .range(B, A, 2)) { .print("pair ", A, B) };
    for (.range(E, 5, 1)) { .print("never ", E) };
    .print("done");
    .stopMAS.
