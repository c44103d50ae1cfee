// .abolish takes one argument, a belief of a known predicate (docs/language.md,
// "Queries of the belief base").
!go(b(1)).
+!go(B) <- .abolish(B); .abolish(b(_), x).
// expected-error@-1:21 {{'.abolish' of a belief given by a variable is not supported by the embedded profile: beliefs must name a fixed predicate so that the plan library can be analysed}}
// expected-error@-2:25 {{internal action '.abolish' takes 1 argument, not 2}}
