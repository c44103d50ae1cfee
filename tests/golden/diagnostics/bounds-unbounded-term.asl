// '!build(N - 1, [N | Acc])' passes on a list one element longer than the
// one it got: nothing bounds its length, so no room for 'Acc' is enough.
// A constant larger than a term can hold is the same error.
!build(3, []).
!show.
+!build(0, L) <- .print(L).
+!build(N, Acc) : N > 0 <- !build(N - 1, [N | Acc]).
// expected-error@-1:42 {{this term can take more than 32 cells, the most a term can hold}}
// expected-note@* {{a variable bound to a structure or list holds a copy of it; a list that a recursion keeps extending has no static bound}}
+!show <- .print([1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]).
// expected-error@-1:18 {{this term can take more than 32 cells, the most a term can hold}}
// expected-note@* {{a variable bound to a structure or list holds a copy of it; a list that a recursion keeps extending has no static bound}}
