// Internal actions under `not` and on either side of `|` in a context, as
// Jason 3.3.2 evaluates them (LogExpr: `not` holds when its operand has no
// solution and binds nothing; `|` gives the left side's solutions, then the
// right's). Recorded from Jason 3.3.2.
// features: print, subgoal, context, library, lists, rules
//
// Derivation:
//   !check(a)    a is a member: `not` fails, the second plan      -> a present
//   !check(d)                                                     -> d absent
//   !either(x)   not in [p, q]; in [x, y]                         -> x in one
//   !either(q)                                                    -> q in one
//   !either(z)                                                    -> z in neither
//   !mixed       either(X) & X > 2, the rule's body .member(X, [1,2]) |
//                .member(X, [3,4]): 1 and 2 fail X > 2, then the right
//                side gives 3                                     -> first above 2 of either: 3
either(X) :- .member(X, [1, 2]) | .member(X, [3, 4]).
!go.
+!go <- !check(a); !check(d); !either(x); !either(q); !either(z); !mixed; .stopMAS.
+!check(X) : not .member(X, [a, b, c]) <- .print(X, " absent").
+!check(X) <- .print(X, " present").
+!either(X) : .member(X, [p, q]) | .member(X, [x, y]) <- .print(X, " in one").
+!either(X) <- .print(X, " in neither").
+!mixed : either(X) & X > 2 <- .print("first above 2 of either: ", X).
