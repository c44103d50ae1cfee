// Constructs inside the profile that code generation does not compile yet:
// each is an error naming the construct, never a silent change. (Rules,
// also beside beliefs of the same predicate, `for` loops and test-goal
// plans compile: they are here to show they are no error.)
near(X) :- X < 3.
seen(1)[source(self)].
// expected-error@-1:1 {{an annotated belief is not compiled yet: annotations are not compiled yet}}
!start.
+!start <- for (seen(X)) { .print(X) }; ?where(W); .print(W); move(1).
// expected-error@-1:63 {{action 'move' without a declaration is not compiled yet: compiled actions need their types: give an --interface or --board}}
+?where(here).
+!g(X) : near(X) <- .print(X).
// expected-warning@-1:1 {{this plan can never run: nothing posts '+!g/1'}}
seen(2).
seen(Y) :- Y > 2.
// A loop keeps one cell per variable and solution: 'P' can hold p(1, 2).
pos(p(1, 2)).
+!loop <- for (pos(P)) { .print(P) }.
// expected-warning@-1:1 {{this plan can never run: nothing posts '+!loop/0'}}
// expected-error@-2:11 {{a 'for' loop whose variables can hold structures or lists is not compiled yet: a loop keeps one cell per variable and solution}}
