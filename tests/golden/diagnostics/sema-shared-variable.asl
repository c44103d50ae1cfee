// Jason lets two variables share an unbound variable: binding P to
// pos(A, B) with A and B unbound makes P's parts and A, B one, and `X = Y`
// on two unbound variables makes them one. A compiled variable holds a
// ground copy of its value, so wherever a variable that may be unbound can
// take a structure with unbound variables inside, or meet another unbound
// variable, the program is rejected (docs/language.md). What stays accepted
// is below the errors: the structure matched in the trigger, structures
// matched part by part, ground values, `X = X`.
!start.

+!start <-
    !get(pos(A, B));
    .print(A, B);
    X = Y;
// expected-error@-1:5 {{'X' and 'Y' may both be unbound here, and '=' would make them one variable; compiled variables hold ground copies and cannot share unbound variables as Jason does}}
    Y = 1;
    .print(X);
    Z = f(W, 2);
// expected-error@-1:5 {{'Z' may be bound here to a structure with 'W' unbound inside; compiled variables hold ground copies and cannot share unbound variables as Jason does}}
    W = 1;
    [_ | T] = [1, V];
// expected-error@-1:10 {{'T' may be bound here to a structure with 'V' unbound inside; compiled variables hold ground copies and cannot share unbound variables as Jason does}}
    V = 2;
    !use(Z, T);
    !parts(pos(C, D));
    .print(C, D);
    f(E, b) = f(a, F);
    G = E; H = g(E, F); I = 3; I = I;
    .print(G, H, I);
    !anything(f(_)).

+!get(P) <- P = pos(1, 2).
// expected-error@-1:7 {{'P' may be bound here to a structure with 'A' unbound inside; compiled variables hold ground copies and cannot share unbound variables as Jason does}}
// expected-note@12:10 {{the structure is built here}}

+!parts(pos(X, Y)) <- X = 1; Y = 2.

+!use(_, _).

+!anything(Q) <- .print(Q).
// expected-error@-1:12 {{'Q' may be bound here to a structure with '_' unbound inside; compiled variables hold ground copies and cannot share unbound variables as Jason does}}
// expected-note@30:15 {{the structure is built here}}
