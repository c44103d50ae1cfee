// A goal that posts itself with '!' before its plan ends stacks a frame per
// round: the intention stack is unbounded. (A '!g' that is the last formula
// of a plan for the same goal runs in constant stack; see bounds-tail.asl in
// tests/bounds.) The analysis keeps no values: that the context N > 0 and
// the argument N - 1 end the recursion after 4 frames does not count.
!down(3).
+!down(N) : N > 0 <- !down(N - 1); .print(N).
// expected-error@-1:22 {{the intention stack is unbounded: '+!down/1' can run again before its plan ends, through '!down'}}
// expected-note@* {{only a '!g' that is the last formula of a plan for the same goal runs in constant stack, if it binds none of the plan's unbound trigger variables; a goal that posts itself with a proper part of a ground trigger argument (a list's tail) stacks as many frames as that argument allows}}
+!down(_).

