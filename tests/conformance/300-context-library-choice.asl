// Internal actions on lists and terms as goals of a plan's context, as
// Jason 3.3.2 runs them (InternalActionLiteral.logicalConsequence: the
// action runs while the plan is chosen; true or false, or its iterator of
// unifiers). A context that holds chooses its plan; one where the action
// fails, or where Jason throws for a wrong argument (.nth out of range,
// .nth on an atom: Jason logs the error and the context is false), lets
// the next plan be tried. Recorded from Jason 3.3.2.
// features: print, subgoal, context, library, lists
//
// Derivation:
//   !classify([a, b])   .list holds, .empty fails; .length binds 2   -> list of 2
//   !classify([])       .list and .empty hold                        -> empty list
//   !classify(5)        no list; .number holds                       -> number 5
//   !classify(2.5)                                                   -> number 2.5
//   !classify(foo)      none of the contexts                         -> other foo
//   !pick(b, ...)       .member(b, [a,b,c]) holds                    -> b is in [a,b,c]
//   !pick(z, ...)                                                    -> z is not in [a,b,c]
//   !third([x, y, z])   .nth(2, L, E): E = z                         -> third z
//   !third([x])         index 2 out of range: Jason throws, false    -> no third in [x]
//   !third(abc)         not a list: Jason throws, false              -> no third in abc
!go.
+!go <- !classify([a, b]); !classify([]); !classify(5); !classify(2.5); !classify(foo);
        !pick(b, [a, b, c]); !pick(z, [a, b, c]); !third([x, y, z]); !third([x]); !third(abc); .stopMAS.
+!classify(L) : .list(L) & .empty(L) <- .print("empty list").
+!classify(L) : .list(L) & .length(L, N) <- .print("list of ", N).
+!classify(X) : .number(X) <- .print("number ", X).
+!classify(X) <- .print("other ", X).
+!pick(X, L) : .member(X, L) <- .print(X, " is in ", L).
+!pick(X, L) <- .print(X, " is not in ", L).
+!third(L) : .nth(2, L, E) <- .print("third ", E).
+!third(L) <- .print("no third in ", L).
