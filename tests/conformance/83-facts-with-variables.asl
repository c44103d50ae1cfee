// An initial belief with variables is a rule with the body 'true', as
// Jason's Agent.addInitialBelsInBB makes it: queries answer it in
// belief-base order (source order for initial beliefs and rules), and it
// raises no +b event.
// features: print, rules, beliefs, for, belief-plans
// tight: intention_stack_depth events
//
// Derivation. The initial belief likes(bob, tea) raises +likes(bob, tea);
// the rule likes(_, icecream) raises nothing. Events: +likes(bob, tea),
// then !main. Cycle 1: a new intention for +likes prints   -> added bob tea
// Cycle 2 selects +!main: its context last([a, b, c], L) goes down the
// second clause twice (T = [b, c], then [c]) and ends at the fact
// last([X], X) with X = c                                     -> c
// ?likes(anyone, W): likes(_, icecream) (a rule now, first in source order)
// answers before the belief likes(bob, tea)                   -> icecream
// for (likes(bob, D)): the rule gives icecream, the belief tea -> icecream, tea
// Expected stdout:
//   added bob tea
//   c
//   icecream
//   icecream
//   tea
last([X], X).
last([_ | T], X) :- last(T, X).
likes(_, icecream).
likes(bob, tea).
!main.
+!main : last([a, b, c], L) <- .print(L); ?likes(anyone, W); .print(W); for (likes(bob, D)) { .print(D) }.
+likes(A, B) <- .print("added ", A, " ", B).
