// Constructs inside the profile that code generation does not compile yet:
// each is an error naming the construct, never a silent change. (Rules,
// also beside beliefs of the same predicate, `for` loops (also over
// structures), test-goal plans and annotated beliefs compile: they are here
// to show they are no error.)
near(X) :- X < 3.
seen(1)[source(self)].
!start.
+!start <- for (seen(X)) { .print(X) }; ?where(W); .print(W); move(1).
// expected-error@-1:63 {{action 'move' without a declaration is not compiled yet: compiled actions need their types: give an --interface or --board}}
+?where(here).
+!g(X) : near(X) <- .print(X).
// expected-warning@-1:1 {{this plan can never run: nothing posts '+!g/1'}}
seen(2).
seen(Y) :- Y > 2.
// A loop keeps each variable's room per solution: 'P' can hold p(1, 2).
pos(p(1, 2)).
+!loop <- for (pos(P)) { .print(P) }.
// expected-warning@-1:1 {{this plan can never run: nothing posts '+!loop/0'}}
// Annotations belong to beliefs (and source(self) to goals), and what a belief can hold is counted
// from the program's text.
!tell[urgent].
// expected-error@-1:2 {{an initial goal with annotations is not compiled yet: only beliefs carry annotations}}
+!tell[urgent(S)] <- +heard(1)[from(S)].
// expected-error@-1:1 {{an annotated goal trigger is not compiled yet: only beliefs carry annotations}}
// expected-error@-2:23 {{an annotation with variables in a belief change is not compiled yet: the annotations a belief can hold are counted from the program's text}}
