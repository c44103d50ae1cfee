// The function .count(Q) is compiled in plan bodies only (docs/language.md,
// "Queries of the belief base"): in a context it is an error.
b(1).
!go.
+!go : .count(b(_)) > 0 <- .print(.count(b(_))).
// expected-error@-1:8 {{arithmetic function '.count/1' is not supported by the embedded profile: outside plan bodies (a context, a rule) the query it counts is not compiled yet}}
