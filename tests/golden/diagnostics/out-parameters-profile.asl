// ARGS: --interface out-parameters-profile.asi --error-limit=0
// A user internal action is compiled only where the interface declares it
// (`internal LIB.NAME(TYPES).`), and only as a formula of a plan body: in a
// context, an if condition or a rule it is an error.
!go.
+!go <- mylib.dist(1, 2, D); mylib.uptime(S); .print(D, S).
// expected-error@-1:30 {{the user-defined internal action 'mylib.uptime' is not supported by the embedded profile: internal actions are Java classes in Jason; declare it in an interface file, 'internal mylib.uptime(TYPES).', to call a C function}}
+!near : mylib.dist(1, 2, D) & D < 3 <- .print(D).
// expected-error@-1:10 {{the user internal action 'mylib.dist' in a context or rule is not supported by the embedded profile: it is compiled as a formula of a plan body; in contexts and rules it is not implemented yet}}
+!test <- if (mylib.dist(1, 2, 1)) { .print(yes) }.
// expected-error@-1:15 {{the user internal action 'mylib.dist' in a context or rule is not supported}}
close(A, B) :- mylib.dist(A, B, D) & D < 2.
// expected-error@-1:16 {{the user internal action 'mylib.dist' in a context or rule is not supported}}
