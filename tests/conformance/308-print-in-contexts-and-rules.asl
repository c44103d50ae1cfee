// .print and .println as goals of a context, a condition and a rule body,
// as Jason 3.3.2 proves them: the action prints each time the search
// reaches it, also after backtracking into a goal before it, and holds
// (InternalActionLiteral.logicalConsequence runs jason.stdlib.print).
// Recorded from Jason 3.3.2.
// features: print, subgoal, context, library, lists, rules, if
//
// Derivation:
//   first +!go: big(1) prints "testing 1", then 1 > 2 fails     -> testing 1
//   second +!go: its context prints, then big(3)                  -> second plan's context, testing 3
//   the plan runs                                                 -> chosen with 3
//   +!next: traced(X) & X > 2: the rule prints each member it tries;
//   1 fails X > 1, 2 fails X > 2 (back into .member), 3 holds     -> try 1, try 2, try 3
//                                                                 -> found 3
//   if (.print("a condition") & false): prints, fails             -> a condition, else
!go.
big(X) :- .print("testing ", X) & X > 2.
traced(X) :- .member(X, [1, 2, 3]) & .println("try ", X) & X > 1.
+!go : big(1) <- .print("never").
+!go : .print("second plan's context") & big(3) <- .print("chosen with 3"); !next.
+!next : traced(X) & X > 2 <- .print("found ", X); !last.
+!last <- if (.print("a condition") & false) { .print("no") } else { .print("else") }; .stopMAS.
