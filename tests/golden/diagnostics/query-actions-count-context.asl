// The function .count(Q) and the query actions are compiled in plan bodies only (docs/language.md,
// "Queries of the belief base"): in a context it is an error.
b(1).
!go.
+!go : .count(b(_)) > 0 <- .print(.count(b(_))).
// expected-error@-1:8 {{arithmetic function '.count/1' is not supported by the embedded profile: outside plan bodies (a context, a rule) the query it counts is not compiled yet}}
// So are the query actions, in a context and in a rule.
+!go2 : .findall(X, b(X), L) <- .print(L).
// expected-error@-1:9 {{internal action '.findall' in a context or rule is not supported by the embedded profile: the query it searches is compiled in plan bodies; in contexts and rules it is not implemented yet}}
r(N) :- .count(b(_), N).
// expected-error@-1:9 {{internal action '.count' in a context or rule is not supported}}
