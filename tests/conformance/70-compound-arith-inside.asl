// Structures and lists with numbers and arithmetic inside: negative and
// fractional numbers print minimally inside terms; arithmetic inside a
// structure or list is evaluated when the term is built (by '=', '+b',
// '!g'); a list with a bound tail variable; '[1 | R] = [1]' gives R = [];
// a context reads list heads of a stored structure.
// features: print, arith, constraint, beliefs, test-goal, subgoal, if, compound-binding
// tight: intention_stack_depth intentions events beliefs
//
// Derivation (one intention; b/1 holds at most one belief):
//   X = p(-1, [2.5, -0.5])                      -> p(-1,[2.5,-0.5])
//   T = [3]; L = [1, 2 | T]                     -> [1,2,3]
//   [1 | R] = [1]                               -> []
//   Y = f([], [[[[1]]]])                        -> f([],[[[[1]]]])
//   N = 2; Z = p(N * 3, [N + 1, 7 / 2])         -> p(6,[3,3.5])
//   W = [1 + 2, 3 * 4]                          -> [3,12]
//   +b(p(N + 1, [N])); ?b(B): B = p(3,[2])      -> p(3,[2])
//   !show(q(N - 5, [N * N])): S = q(-3,[4])     -> q(-3,[4])
//   not b(p(_, [3 | _])) holds (the list is [2]), b(p(_, [2 | _])) holds
//                                               -> yes
// Expected stdout:
//   p(-1,[2.5,-0.5])
//   [1,2,3]
//   []
//   f([],[[[[1]]]])
//   p(6,[3,3.5])
//   [3,12]
//   p(3,[2])
//   q(-3,[4])
//   yes
{ capacity(b/1, 1) }
!g.
+!g <-
    X = p(-1, [2.5, -0.5]);
    .print(X);
    T = [3];
    L = [1, 2 | T];
    .print(L);
    [1 | R] = [1];
    .print(R);
    Y = f([], [[[[1]]]]);
    .print(Y);
    N = 2;
    Z = p(N * 3, [N + 1, 7 / 2]);
    .print(Z);
    W = [1 + 2, 3 * 4];
    .print(W);
    +b(p(N + 1, [N]));
    ?b(B);
    .print(B);
    !show(q(N - 5, [N * N]));
    if (not b(p(_, [3 | _])) & b(p(_, [2 | _]))) { .print(yes) } else { .print(no) }.
+!show(S) <- .print(S).
