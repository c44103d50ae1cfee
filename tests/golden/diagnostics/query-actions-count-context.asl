// The function .count(Q) and the query actions are compiled in plan bodies and
// contexts (docs/language.md, "Queries of the belief base"): in a rule they are an error.
b(1).
!go.
+!go : .count(b(_)) > 0 & .findall(X, b(X), L) <- .print(.count(b(_)), L).
r(N) :- .count(b(_), N).
// expected-error@-1:9 {{internal action '.count' in a rule is not supported by the embedded profile: the query it searches is compiled in plan bodies and contexts; in rules it is not implemented yet}}
s(N) :- N = .count(b(_)) + 1.
// expected-error@-1:13 {{arithmetic function '.count/1' is not supported by the embedded profile: in a rule, or in a context outside a relation, the query it counts is not compiled yet}}
// A count inside the query of another is not compiled yet.
+!go3 : .count(.count(b(_)) > 0) > 0 <- true.
// expected-error@-1:9 {{a '.count(Q)' whose query counts with '.count' again is not supported by the embedded profile: not implemented yet}}
