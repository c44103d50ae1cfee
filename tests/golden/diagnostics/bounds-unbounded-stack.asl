// A goal that posts itself with '!' before its plan ends stacks a frame per
// round: the intention stack is unbounded when nothing ends the rounds.
// Here no context stops the count (with ': N > 0' it would: the rounds are
// then the steps from 3 down to 1, tests/bounds/goal-countdown.asl). (A
// '!g' that is the last formula of a plan for the same goal runs in
// constant stack; see bounds-tail.asl in tests/bounds.)
!down(3).
+!down(N) <- !down(N - 1); .print(N).
// expected-error@-1:14 {{the intention stack is unbounded: '+!down/1' can run again before its plan ends, through '!down'}}
// expected-note@* {{only a '!g' that is the last formula of a plan for the same goal runs in constant stack, if it binds none of the plan's unbound trigger variables; a goal that posts itself with a proper part of a ground trigger argument (a list's tail), or with 'N - c' under a context 'N > L', stacks as many frames as that allows}}
