// '==' and '\==' on nested lists and structures held by variables:
// comparison is structural, element by element; a string and an atom of
// the same text differ; lists of different lengths differ; a variable
// bound to a list is used inside a larger term.
// features: print, constraint, if, compound-binding
// tight: intention_stack_depth intentions events beliefs
//
// Derivation (one intention):
//   X = f([1, g(a)], "s"); Y = the same term; Z = f([1, g(b)], "s")
//   X == Y: same functor, same arguments, deep        -> eq1
//   X \== Z: g(a) and g(b) differ                      -> ne2
//   X == f([1, g(a)], s): "s" is a string, s an atom   -> ne3
//   [X, [Y]] == [f([1, g(a)], "s"), [Y]]: equal        -> eq4
//   L = [1, 2]; L \== [1, 2, 3]: lengths differ        -> ne5
//   K = [L | L] = [[1,2],1,2]; K == [[1, 2], 1, 2]     -> eq6
//   .print(K)                                          -> [[1,2],1,2]
// Expected stdout:
//   eq1
//   ne2
//   ne3
//   eq4
//   ne5
//   eq6
//   [[1,2],1,2]
!go.
+!go <-
    X = f([1, g(a)], "s");
    Y = f([1, g(a)], "s");
    Z = f([1, g(b)], "s");
    if (X == Y) { .print("eq1") } else { .print("ne1") };
    if (X \== Z) { .print("ne2") } else { .print("eq2") };
    if (X == f([1, g(a)], s)) { .print("eq3") } else { .print("ne3") };
    if ([X, [Y]] == [f([1, g(a)], "s"), [Y]]) { .print("eq4") } else { .print("ne4") };
    L = [1, 2];
    if (L \== [1, 2, 3]) { .print("ne5") } else { .print("eq5") };
    K = [L | L];
    if (K == [[1, 2], 1, 2]) { .print("eq6") } else { .print("ne6") };
    .print(K).
