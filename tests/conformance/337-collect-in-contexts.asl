// .findall, .setof and .count as goals of contexts and conditions, as
// Jason 3.3.2 runs them (each holds once, its result unified with the
// last argument; the query's own bindings stay inside): beside beliefs,
// rules and relations, after goals that bind what the query reads, with
// backtracking into the goals before it, nested, under `not`, and in
// if, while and for conditions. Recorded from Jason.
// features: print, compound-binding, library, rules
//
// Derivation (b(1), b(2), b(3) and c(2) held; r(X) holds for b(X) > 1):
//   +!start: L = [1,2,3], N = 3                          -> [1,2,3] 3
//   +!two: Y = 2; b(2), b(3) are >= 2: N = 2 > 1           -> count 2
//   +!three: X-Y is arithmetic in the template: X in 1..3, Y in 2..3,
//     sorted, no duplicates: 1-3, 1-2 / 2-3, 2-2 / 3-3, 3-2 -> [-2,-1,0,1]
//   +!four: L = [2,3]; M: the b(Y) not in L                 -> [2,3][1]
//   +!five: X = 1: [2,3] has length 2, retried; X = 2: [3] -> five 2[3]
//   +!six: r(X) from X = 2: [3] is not empty; X = 3: []     -> last 3 []
//   +!nest: each b(X) with the list of the b(Y) below it    -> [p(1,[]),p(2,[1]),p(3,[1,2])]
//   +!cond: if: 3 b beliefs                                 -> many 3
//     while: [1,2,3] has K = 3, b(3) goes; [1,2], b(2) goes; [1] stops
//                                                           -> [1,2,3] then [1,2]
//     for: the b(W) left, [1], each member                  -> m 1
//   +!neg: the b(_) are not none; nothing is false          -> neg []
//   +!alt: [1] is not empty, so the left side fails and its L is
//     unbound again for the right side                      -> alt [7]
// Expected stdout: the right-hand sides above, in order.
// tight: intentions events
b(1). b(2). b(3).
c(2).
r(X) :- b(X) & X > 1.
!start.
+!start : .findall(X, b(X), L) & .length(L, N) <- .print(L, " ", N); !two.
+!two : c(Y) & .count(b(Z) & Z >= Y, N) & N > 1 <- .print("count ", N); !three.
+!three : .setof(X-Y, b(X) & r(Y), S) <- .print(S); !four.
+!four : .findall(X, r(X), L) & .findall(Y, b(Y) & not .member(Y, L), M) <- .print(L, M); !five.
+!five : b(X) & .findall(Y, b(Y) & Y > X, L) & .length(L, 1) <- .print("five ", X, L); !six.
+!six : r(X) & .findall(Y, r(Y) & Y > X, L) & .length(L, 0) <- .print("last ", X, " ", L); !nest.
+!nest : .findall(p(X, L), b(X) & .findall(Y, b(Y) & Y < X, L), R) <- .print(R); !cond.
+!cond <- if (.count(b(_), N) & N > 2) { .print("many ", N) } else { .print("few") };
  while (.findall(Z, b(Z), Zs) & .length(Zs, K) & K > 1) { .abolish(b(K)); .print(Zs) };
  for (.findall(W, b(W), Ws) & .member(M, Ws)) { .print("m ", M) };
  !neg.
+!neg : not .findall(x, b(_), []) & .findall(1, false, E) <- .print("neg ", E); !alt.
+!alt : (.findall(X, b(X), L) & .length(L, 0)) | L = [7] <- .print("alt ", L).
