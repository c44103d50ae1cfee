// A recursive rule whose recursion no argument bounds (count/2 counts a
// number down; the term N - 1 is not a part of N) is assumed to nest 8
// deep: a warning, with the directive that sets the depth. A rule that
// recurses on a proper part of a ground argument (len/2) and one with a
// declared depth (down/1) get none; a malformed depth directive is an
// error.
{ depth(down/1, 4) }
{ depth(down, 4) }
// expected-error@-1:3 {{expected '{ depth(name/arity, N) }' with N a positive integer}}
count(0).
count(N) :- N > 0 & count(N - 1).
// expected-warning@-1:1 {{no argument of 'count/1' shrinks at every recursive call: the rule solver is sized for 8 nested calls, and a deeper proof stops the agent with a fault}}
// expected-note@* {{declare how deep it can go with '{ depth(count/1, N) }'}}
len([], 0).
len([_ | T], N) :- len(T, M) & N = M + 1.
down(0).
down(N) :- N > 0 & down(N - 1).
!main.
+!main : count(3) & len([a], L) & down(2) <- .print(L).
