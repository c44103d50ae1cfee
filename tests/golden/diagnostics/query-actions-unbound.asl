// The template of .findall must be bound by its query (or before the call):
// Jason would list fresh variables, which compiled variables cannot be.
n(1).
!go.
+!go <- .findall(Z, n(_), L); .print(L).
// expected-error@-1:18 {{variable 'Z' may be unbound here, but '.findall' needs its value}}
// expected-warning@-2:18 {{variable 'Z' occurs only once in this plan; write '_' or '_Z' if that is intended}}
