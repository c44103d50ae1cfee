// ARGS: --error-limit=0
// The internal actions on lists and terms that are compiled to runtime
// calls: a call with an arity Jason rejects is an error, a form Jason
// accepts that is not compiled yet is one too, also in a context
// (library-actions-unbound.asl: the arguments they read).
+!arity <- .member(a); .nth(1, [a]); .length([a], N, M).
// expected-error@-1:12 {{internal action '.member' takes 2 arguments, not 1}}
// expected-error@-2:24 {{internal action '.nth' takes 3 arguments, not 2}}
// expected-error@-3:38 {{internal action '.length' takes 2 arguments, not 3}}
+!query <- .max(X, item(X), M); .print(M).
// expected-error@-1:12 {{internal action '.max' with 3 arguments is not supported by the embedded profile: not implemented yet (the form with 2 arguments is compiled)}}
+!short <- .concat(R); .print(R).
// expected-error@-1:12 {{internal action '.concat' with 1 argument is not supported by the embedded profile: not implemented yet (the form with 2 or more arguments is compiled)}}
+!ctx : .member(X) <- .print(X).
// expected-error@-1:9 {{internal action '.member' takes 2 arguments, not 1}}
// .print is a goal of contexts and rules, but not of a `for` query, whose
// solutions are found before the loop starts.
!printed.
+!printed <- for (.member(X, [a]) & .print(X)) { .print(X) }.
// expected-error@-1:37 {{'.print' in a 'for' query is not supported}}
