// The arithmetic function .count(Q) in plan bodies, as Jason 3.3.2
// evaluates it (jason.functions.Count, registered as `.count`: the number
// of solutions of the query's logicalConsequence, where the expression is
// evaluated): in a constraint, a .print argument, a belief added, an `if`
// and a `while` condition, several in one expression; beside the internal
// action .count(Q, N).
// features: print, constraint, library, rules, belief-change, if, while
//
// Derivation:
//   .count(b(_)) + 1: three b                               -> count plus one: 4
//   .count(big(_)): the rule's solutions 2, 3               -> in a print: 2
//   -+seen(.count(b(X) & X < 3)): 1 and 2; ?seen(S)         -> stored: 2
//   .count(c(_)) > 0                                        -> if: some c
//   3 * 1 - 0                                               -> two counts: 3
//   -b(1); while some b is left: K the count, Y the first (the query's
//     bindings are its own, ?b(Y) binds Y), -b(Y)           -> while: 2 of 2  while: 3 of 1
//   none left                                               -> none left: 0
// Expected stdout: the eight right-hand sides above, in order.
b(1).
b(2).
b(3).
c(x).
big(X) :- b(X) & X > 1.
!go.
+!go <-
    N = .count(b(_)) + 1;
    .print("count plus one: ", N);
    .print("in a print: ", .count(big(_)));
    -+seen(.count(b(X) & X < 3));
    ?seen(S);
    .print("stored: ", S);
    if (.count(c(_)) > 0) {
        .print("if: some c");
    }
    M = .count(b(_)) * .count(c(_)) - .count(z(_));
    .print("two counts: ", M);
    -b(1);
    while (.count(b(_)) > 0) {
        .count(b(Y), K);
        ?b(Y);
        -b(Y);
        .print("while: ", Y, " of ", K);
    }
    .print("none left: ", .count(b(_))).
