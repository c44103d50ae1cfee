// A '!g' that is the last formula of a plan for the same goal is no tail
// call when the goal may bind a variable of the plan's trigger: the frame
// must stay to hand that binding back to its own caller (R here), so the
// recursion stacks a frame per round.
!main.
+!main <- !find(0, R); .print(R).
+!find(N, R) : N < 2 <- !find(N + 1, R).
// expected-error@-1:25 {{the intention stack is unbounded: '+!find/2' can run again before its plan ends, through '!find'}}
// expected-note@* {{only a '!g' that is the last formula of a plan for the same goal runs in constant stack, if it binds none of the plan's unbound trigger variables; a goal that posts itself with a proper part of a ground trigger argument (a list's tail), or with 'N - c' under a context 'N > L', stacks as many frames as that allows}}
+!find(N, N).
