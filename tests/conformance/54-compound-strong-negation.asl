// Strong negation on structures: ~at(p(..)) beliefs are a predicate of
// their own, separate from at/1; '?~at(P)' binds a structure, '+~at(..)'
// goes to the front of ~at/1, '-~at(p(1, _))' removes by pattern, and a
// context combines both.
// features: print, beliefs, test-goal, context, subgoal, strong-negation, compound-binding
// tight: intention_stack_depth intentions events
//
// Derivation (one intention; no plan is relevant to a belief change):
//   ?~at(P)            ~at/1 = [p(1,2)]: P = p(1,2)        -> p(1,2)
//   +at(p(3, 4))       at/1 = [p(3,4)]; ~at/1 unchanged
//   +~at(p(5, [6]))    ~at/1 = [p(5,[6]), p(1,2)]
//   ?~at(p(X, Y))      newest first: X = 5, Y = [6]       -> 5 [6]
//   ?at(Q)             Q = p(3,4)                          -> p(3,4)
//   -~at(p(1, _))      removes ~at(p(1,2)); at/1 untouched
//   !check: ~at(p(A, B)) gives A = 5, B = [6]; not ~at(p(1, _)) holds;
//           at(p(3, _)) holds; a ~ literal prints with its tilde
//                                                          -> ~at(p(5,[6]))
// Expected stdout:
//   p(1,2)
//   5 [6]
//   p(3,4)
//   ~at(p(5,[6]))
~at(p(1, 2)).
!go.
+!go <-
    ?~at(P);
    .print(P);
    +at(p(3, 4));
    +~at(p(5, [6]));
    ?~at(p(X, Y));
    .print(X, " ", Y);
    ?at(Q);
    .print(Q);
    -~at(p(1, _));
    !check.
+!check : ~at(p(A, B)) & not ~at(p(1, _)) & at(p(3, _)) <- .print(~at(p(A, B))).
+!check <- .print("no").
