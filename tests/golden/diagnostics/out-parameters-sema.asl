// ARGS: --interface out-parameters.asi
// An out argument is bound once the action (or user internal action)
// has succeeded, with the declared type; it may be unbound before. An in
// argument still needs its value. An out argument that already has a value
// must have the declared type (the call then fails unless the values are
// equal, as Jason's unification).
!go. !unbound. !typed. !arity.
// No error here: D, N and F are bound after their calls, D as an int (so
// `D + 1` is an int), and the list built from D holds no unbound variable.
+!go <- read_distance(D); lookup("wall", N); scale(0.5, F); mylib.dist(D + 1, N, R); L = [D, f(R)];
    .print(L, F); mylib.dist(D, N, R); mylib.dist(1, 2, 1); mylib.dist(3, 4, _).
+!unbound <- lookup(Name, N); .print(N); mylib.dist(A, 2, R); .print(R).
// expected-error@-1:21 {{variable 'Name' may be unbound here, but the action 'lookup' needs its value}}
// expected-warning@-2:21 {{variable 'Name' occurs only once in this plan}}
// expected-error@-3:53 {{variable 'A' may be unbound here, but the internal action 'mylib.dist' needs its value}}
// expected-warning@-4:53 {{variable 'A' occurs only once in this plan}}
+!typed <- X = near; read_distance(X); mylib.dist(1, 2, "far"); lookup("wall", 2.5); read_distance(D); .print(D).
// expected-error@-1:36 {{argument 1 of action 'read_distance' must be int, not atom}}
// expected-note@-2:12 {{'X' is bound to an atom here}}
// expected-error@-3:57 {{argument 3 of internal action 'mylib.dist' must be int, not string}}
// expected-error@-4:80 {{argument 2 of action 'lookup' must be int, not float}}
+!arity <- mylib.dist(1, 2).
// expected-error@-1:12 {{internal action 'mylib.dist' takes 3 arguments, not 2}}
