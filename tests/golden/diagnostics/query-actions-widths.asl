// A .findall's list is sized from its query's solutions (docs/bounds.md,
// "Variable rooms"): a recursive rule does not bound them, and eleven
// beliefs of f(X) (2 cells, and a list cell each) and [] take 34 cells,
// over the 32 a term may hold. Both are errors at the call (the rule's
// depth is declared, so that it draws no warning).
n(1).
n(2).
n(3).
n(4).
n(5).
n(6).
n(7).
n(8).
n(9).
n(10).
n(11).
anc(X, Y) :- n(X) & Y = X.
anc(X, Y) :- n(X) & anc(X, Y).
{ depth(anc/2, 4) }
!go.
+!go <- .findall(Y, anc(1, Y), L); .print(L); .findall(f(X), n(X), M); .print(M).
// expected-error@-1:9 {{this term can take more than 32 cells, the most a term can hold}}
// expected-error@-2:47 {{this term can take more than 32 cells, the most a term can hold}}
// expected-note@* {{its list holds one term per solution of its query, and the solutions have no static bound (a rule that recurses, or more than 64)}}
// expected-note@* {{a variable bound to a structure or list holds a copy of it; a list that a recursion keeps extending has no static bound}}
