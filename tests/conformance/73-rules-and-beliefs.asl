// A predicate with rules and beliefs: Jason keeps a predicate's rules in its
// belief base beside its facts, and a query visits them in belief-base
// order. Initial beliefs and rules keep source order (interleaved as
// written); a belief added at run time goes to the front; removing a belief
// removes a stored one only, never what a rule derives.
// features: print, beliefs, test-goal, context, for, rules
// tight: intention_stack_depth intentions events
//
// Each loop has its own variable: a second `for` over a variable an
// earlier loop bound (and unbound) is not what this case is about.
//
// Derivation (one intention; no plan reacts to seen/1 or flag/0, so no
// belief events). seen/1 is [2, rule big(Y), 1, rule Y = 9, 3]; big(7).
//   for (seen(X)): 2; big(X): 7; 1; X = 9: 9; 3
//                                      -> a 2, a 7, a 1, a 9, a 3
//   +seen(5): in front. ?seen(F): F = 5 -> first 5
//   for (seen(X)): 5 2 7 1 9 3         -> b 5, b 2, b 7, b 1, b 9, b 3
//   -seen(2) removes the initial 2; -seen(7) removes nothing (7 is only
//   derived); -seen(1) removes the 1 between the rules:
//   for (seen(X)): 5 7 9 3             -> c 5, c 7, c 9, c 3
//   +seen(1): in front (not back between the rules). -seen(X): Jason asks
//   seen(X) first: the first answer is the stored 1, which goes
//                                      -> removed 1
//   -seen(3) (the last initial one); +seen(3): in front
//   for (seen(X)): 3 5 7 9             -> d 3, d 5, d 7, d 9
//   !check: seen(9) by the second rule; not seen(4): no stored 4, big(4)
//   fails, 4 = 9 fails                  -> nine, no four
//   +flag; for (flag): the stored flag, then the rule flag :- big(7)
//                                      -> flag, flag
// Expected stdout:
//   a 2
//   a 7
//   a 1
//   a 9
//   a 3
//   first 5
//   b 5
//   b 2
//   b 7
//   b 1
//   b 9
//   b 3
//   c 5
//   c 7
//   c 9
//   c 3
//   removed 1
//   d 3
//   d 5
//   d 7
//   d 9
//   nine, no four
//   flag
//   flag
seen(2).
seen(Y) :- big(Y).
seen(1).
seen(Y) :- Y = 9.
seen(3).
big(7).
flag :- big(7).
!main.
+!main <-
    for (seen(X)) { .print("a ", X) };
    +seen(5);
    ?seen(F);
    .print("first ", F);
    for (seen(B)) { .print("b ", B) };
    -seen(2);
    -seen(7);
    -seen(1);
    for (seen(C)) { .print("c ", C) };
    +seen(1);
    -seen(R);
    .print("removed ", R);
    -seen(3);
    +seen(3);
    for (seen(D)) { .print("d ", D) };
    !check;
    +flag;
    for (flag) { .print("flag") }.
+!check : seen(9) & not seen(4) <- .print("nine, no four").
+!check <- .print("wrong").
