// A goal that posts itself with an argument that does not shrink stacks
// without a bound: '!walk(L)' passes the list it got, not a part of it (and
// a longer list, '!walk([x | L])', is an unbounded term as well).
!walk([a]).
+!walk(L) <- !walk(L); .print(L).
// expected-error@-1:14 {{the intention stack is unbounded: '+!walk/1' can run again before its plan ends, through '!walk'}}
// expected-note@* {{only a '!g' that is the last formula}}
