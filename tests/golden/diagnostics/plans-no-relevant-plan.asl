// A goal that no `+!g` plan is relevant to is a warning: the goal fails as
// soon as it is posted, as in Jason, which runs such a program. Relevance is checked by name and arity, then by the
// constants in the arguments (numbers, strings, atoms, structures, lists).
!strat.
// expected-warning@-1:2 {{no plan handles goal 'strat'; did you mean 'start'?}}
!go(home).
// expected-warning@-1:2 {{no plan handles goal 'go(home)'}}
!go(home, fast).
// expected-warning@-1:2 {{no plan handles goal 'go(home, fast)'}}
!start.
+!start <- !!explore; !report("done"); !at(pos(1, 2)); !visit([a, b]).
// expected-warning@-1:14 {{no plan handles goal 'explore'}}
// expected-warning@-2:24 {{no plan handles goal 'report("done")'}}
// expected-warning@-3:41 {{no plan handles goal 'at(pos(1, 2))'}}
// expected-warning@-4:57 {{no plan handles goal 'visit([a, b])'}}

// Every plan for go/1 expects another constant; the note names each one.
+!go(office) <- .print(office).
// expected-note@-1:6 {{a plan for 'go/1' is here, but its argument 1 'office' does not match 'home'}}
// expected-note@-2:1 {{a plan for 'go/1' is here}}
+!go(lab) <- .print(lab).
// expected-note@-1:6 {{a plan for 'go/1' is here, but its argument 1 'lab' does not match 'home'}}

// An atom is not a string; structures and lists are compared element by element.
+!report(done) <- .print(done).
// expected-note@-1:10 {{its argument 1 'done' does not match '"done"'}}
+!at(pos(1, 3)) <- .print(at).
// expected-note@-1:6 {{its argument 1 'pos(1, 3)' does not match 'pos(1, 2)'}}
+!visit([a]) <- .print(visit).
// expected-note@-1:9 {{its argument 1 '[a]' does not match '[a, b]'}}

// Goals inside if, while and for are checked too. A `-!g` plan alone
// handles the goal, as in Jason: the goal fails and that plan runs.
+!loop(N) : N > 0 <- if (N > 5) { !count(1) } else { !!tick }; while (false) { !stop }.
// expected-warning@-1:36 {{no plan handles goal 'count(1)'}}
// expected-warning@-2:56 {{no plan handles goal 'tick'}}
// expected-warning@-3:1 {{this plan can never run: nothing posts '+!loop/1'}}
+!count(2) <- .print(two).
// expected-note@-1:9 {{a plan for 'count/1' is here, but its argument 1 '2' does not match '1'}}
-!stop <- .print(stop).
