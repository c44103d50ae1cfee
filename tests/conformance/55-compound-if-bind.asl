// 'if' conditions that bind structures and lists: the condition's bindings
// hold in the branch and after the 'if' (Jason composes the condition's
// unifier into the plan's); an elif that takes a stored structure apart;
// a condition that backtracks over beliefs until a list pattern and a test
// hold.
// features: print, beliefs, if, arith, compound-binding
// tight: intention_stack_depth intentions events beliefs
//
// Derivation (one intention; the initial beliefs raise no events, no plan
// is relevant to them). pos/2 = [(r1, p(1,2)), (r2, p(3,[4,5]))]:
//   if (pos(r2, P)) .. else { P = none }
//                            P = p(3,[4,5])             -> r2 at p(3,[4,5])
//   .print(P) after the if   still bound                -> p(3,[4,5])
//   if (pos(r3, Q)): none; elif (pos(R, p(1, Y))): R = r1, Y = 2
//                                                       -> r1 y 2
//   if (pos(_, p(X, [H | T])) & X > 2): pos(r1, p(1,2)) does not match the
//       list pattern; pos(r2, p(3,[4,5])): X = 3, H = 4, T = [5], 3 > 2
//                                                       -> 3 4 [5]
// Expected stdout:
//   r2 at p(3,[4,5])
//   p(3,[4,5])
//   r1 y 2
//   3 4 [5]
pos(r1, p(1, 2)).
pos(r2, p(3, [4, 5])).
!go.
+!go <-
    if (pos(r2, P)) { .print("r2 at ", P) } else { P = none };
    .print(P);
    if (pos(r3, Q)) { .print("r3 at ", Q) }
    elif (pos(R, p(1, Y))) { .print(R, " y ", Y) }
    else { .print(none) };
    if (pos(_, p(X, [H | T])) & X > 2) { .print(X, " ", H, " ", T) }.
