// The function .count(Q) in contexts and in if/while conditions, as Jason
// 3.3.2 evaluates it: where the search reaches the relation it is in,
// under the bindings of the goals before it (retried with them), over
// beliefs and rules. Recorded from Jason.
// features: print, library, rules
//
// Derivation (b(1), b(2), b(3); c(1,a), c(1,b), c(3,c); r(X) for b(X) > 1):
//   +!start: 3 b beliefs, r(2) and r(3)                       -> start 3
//   +!two: X = 1 has two c(1, _)                              -> two 1
//   +!three: X = 2: 0 + 2 is not > 2; X = 3: 1 + 2 is          -> three 3
//   +!four: 3 is not > 5; b(2), b(3) are > 1: N = 2            -> four 2
//     if: X = 1 has two c(1, _), X = 2 none, X = 3 one         -> if 3
//     while: the b(W) with one c(W, _) or more; each round
//       removes c(W, _) for the first such W                   -> w 1, w 1, w 3
// Expected stdout: the right-hand sides above, in order.
// tight: intentions events
b(1). b(2). b(3).
c(1,a). c(1,b). c(3,c).
r(X) :- b(X) & X > 1.
!start.
+!start : .count(b(_)) > 2 & .count(r(_)) == 2 <- .print("start ", .count(b(_))); !two.
+!two : b(X) & .count(c(X, _)) > 1 <- .print("two ", X); !three.
+!three : b(X) & X > 1 & .count(c(X, _)) + .count(r(_)) > 2 <- .print("three ", X); !four.
+!four : not (.count(b(_)) > 5) & .count(b(Y) & Y > 1) = N <- .print("four ", N);
   if (b(X) & .count(c(X, _)) == 1) { .print("if ", X) };
   while (b(W) & .count(c(W, _)) > 0) { .print("w ", W); -c(W, _) }.
