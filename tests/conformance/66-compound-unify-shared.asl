// '=' between two terms that share variables: a variable bound by an
// earlier argument of the same unification is then unified with a later
// variable, which receives the whole structure or list.
// features: print, constraint, compound-binding
// tight: intention_stack_depth intentions events beliefs
//
// Derivation (one intention). Unification goes argument by argument:
//   [X, Y] = [[1, 2], X]        X = [1,2]; then Y meets X = [1,2]: Y = [1,2]
//                                                      -> [1,2] [1,2]
//   p(A, B, C) = p(f(1, [2]), A, [B, B])
//                               A = f(1,[2]); B = A = f(1,[2]);
//                               C = [f(1,[2]),f(1,[2])]
//                                                      -> f(1,[2]) f(1,[2]) [f(1,[2]),f(1,[2])]
// Expected stdout:
//   [1,2] [1,2]
//   f(1,[2]) f(1,[2]) [f(1,[2]),f(1,[2])]
!go.
+!go <-
    [X, Y] = [[1, 2], X];
    .print(X, " ", Y);
    p(A, B, C) = p(f(1, [2]), A, [B, B]);
    .print(A, " ", B, " ", C).
