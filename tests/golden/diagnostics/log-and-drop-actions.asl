// .log needs an atom for its level; the .drop_all_* actions take no
// argument (Jason's checkArguments).
+!g <- .log(X, "a").
// expected-error@-1:13 {{this level of '.log' is not supported by the embedded profile: the level is an atom: severe, warning, info, fine, finer or finest}}
+!h <- .log.
// expected-error@-1:8 {{'.log' without a level is not supported}}
+!i <- .drop_all_intentions(1).
// expected-error@-1:8 {{internal action '.drop_all_intentions' takes 0 arguments, not 1}}
+!j <- .drop_all_desires(a, b).
// expected-error@-1:8 {{internal action '.drop_all_desires' takes 0 arguments, not 2}}
+!k <- .log(warning, "shown"); .log(finer, "not shown"); .drop_all_events.
