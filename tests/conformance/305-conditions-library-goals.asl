// Internal actions in `if`, `elif` and `while` conditions, as Jason 3.3.2
// tests them: the condition is a logical consequence (the first solution
// binds its variables for the branch), backtracking into .member and .nth
// as in a context; `while` tests again before each iteration. Recorded
// from Jason 3.3.2.
// features: print, if, while, library, lists, beliefs
//
// Derivation (L = [3, 1, 4]):
//   if (.member(X, L) & X > 3)          3, 1 fail; 4           -> found 4
//   if (.member(Y, L) & Y > 9) elif (.nth(I, L, 1))  none above 9; 1 at index 1 -> 1 at 1
//   if (not .member(7, L))                                     -> 7 absent
//   if (.length(L, 3) & .list(L))                              -> three
//   while (queue(Q) & .length(Q, N) & N > 0): takes the head and replaces the
//   queue, until it is empty                                   -> took a of 3, took b of 2, took c of 1
//   then                                                       -> drained
queue([a, b, c]).
!go.
+!go <-
    L = [3, 1, 4];
    if (.member(X, L) & X > 3) { .print("found ", X) } else { .print("none") };
    if (.member(Y, L) & Y > 9) { .print("found ", Y) } elif (.nth(I, L, 1)) { .print("1 at ", I) } else { .print("no") };
    if (not .member(7, L)) { .print("7 absent") };
    if (.length(L, 3) & .list(L)) { .print("three") };
    while (queue(Q) & .length(Q, N) & N > 0) { .nth(0, Q, H); .delete(0, Q, R); -+queue(R); .print("took ", H, " of ", N) };
    .print("drained");
    .stopMAS.
