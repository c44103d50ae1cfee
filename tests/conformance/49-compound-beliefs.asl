// Structures and lists stored in beliefs and read back: '+b' of a list and
// of structures, '?b' taking a stored structure apart, '-b(f(1, X))'
// removing the first belief that matches the pattern (and binding X),
// '-+b' replacing a list, and a context reading the results.
// features: print, beliefs, test-goal, context, subgoal, compound-binding
//
// Derivation (one intention; no plan is relevant to any belief change, so
// no belief event is ever handled by a plan). Beliefs added at run time go
// to the front of their predicate's list:
//   +path([a, b, c])            path/1 = [path([a,b,c])]
//   +item(f(1, g(2)))           item/1 = [f(1,g(2))]
//   +item(f(3, g(4)))           item/1 = [f(3,g(4)), f(1,g(2))]
//   ?item(f(A, B))              newest first: A = 3, B = g(4)
//   .print(A, " ", B)                                   -> 3 g(4)
//   -item(f(1, X))              removes item(f(1,g(2))), X = g(2)
//   .print(X)                                           -> g(2)
//   ?path([First | Rest])       First = a, Rest = [b,c]
//   .print(First, " ", Rest)                            -> a [b,c]
//   -+path([d, [e]])            removes path([a,b,c]), adds path([d,[e]])
//   ?path(P); .print(P)                                 -> [d,[e]]
//   !check: item(I) gives I = f(3,g(4)); not item(f(1, _)) holds (it was
//           removed); path([_, [E]]) gives E = e       -> f(3,g(4)) e
// Expected stdout:
//   3 g(4)
//   g(2)
//   a [b,c]
//   [d,[e]]
//   f(3,g(4)) e
!go.
+!go <-
    +path([a, b, c]);
    +item(f(1, g(2)));
    +item(f(3, g(4)));
    ?item(f(A, B));
    .print(A, " ", B);
    -item(f(1, X));
    .print(X);
    ?path([First | Rest]);
    .print(First, " ", Rest);
    -+path([d, [e]]);
    ?path(P);
    .print(P);
    !check.
+!check : item(I) & not item(f(1, _)) & path([_, [E]]) <- .print(I, " ", E).
+!check <- .print("no").
