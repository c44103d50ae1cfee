// ARGS: --error-limit=0
// Constructs Jason accepts that the embedded profile does not compile: each
// is an error that names the construct and the reason.
{ register_function("stats.mean") }
// expected-error@-1 {{the 'register_function' directive is not supported}}
{ includ("x.asl") }
// expected-error@-1:3 {{unknown directive 'includ'; did you mean 'include'?}}
count(0).
+!dyn <- .add_plan({+!x <- y}).
// expected-error@-1:10 {{internal action '.add_plan' is not supported by the embedded profile: the plan library is fixed at compile time}}
+!dyn2 <- +{+!x <- y}.
// expected-error@-1:11 {{adding or removing plans at run time is not supported}}
+!send <- .send(bob, tell, hi).
// expected-error@-1:11 {{internal action '.send' is not supported by the embedded profile: one agent runs per program}}
+!typo <- .prnt(hello).
// expected-error@-1:11 {{unknown internal action '.prnt'; did you mean '.print'?}}
+!weird <- .frobnicate(1).
// expected-error@-1:12 {{unknown internal action '.frobnicate'}}
+!ns <- N::bump.
// expected-error@-1:9 {{a namespace given by a variable 'N::bump' is not supported}}
+!fork <- !a |&| !b.
// expected-error@-1:11 {{fork/join '|&|' is not supported}}
+!forkany <- !a ||| !b.
// expected-error@-1:14 {{fork/join '|||' is not supported}}
^!watch[state(S)] <- .print(S).
// expected-error@-1:1 {{a goal-state trigger '^!watch[state(S)]' is not supported}}
+!G <- .print(G).
// expected-error@-1:1 {{a trigger given by a variable '+!G' is not supported}}
+!meta(G) <- !G.
// expected-error@-1:15 {{a goal given by a variable 'G' is not supported}}
+!univ(T) <- T =.. [F, Args].
// expected-error@-1:16 {{'=..' (univ) is not supported}}
+!front <- +<b(1).
// expected-error@-1:12 {{the belief operator '+<' is not supported}}
+!back <- +>b(1).
// expected-error@-1:11 {{the belief operator '+>' is not supported}}
+!focus <- ++b(1); --b(1).
// expected-error@-1:12 {{the belief operator '++' is not supported}}
// expected-error@-2:20 {{the belief operator '--' is not supported}}
+!user <- mylib.uptime(S).
// expected-error@-1:11 {{the user-defined internal action 'mylib.uptime' is not supported}}
+!ctx : .stopMAS <- true.
// expected-error@-1:9 {{internal action '.stopMAS' in a context or rule is not supported}}
-?where(_) <- true.
// expected-error@-1:1 {{a test-goal failure plan '-?where(_)' is not supported by the embedded profile: not implemented yet}}
+!er <: done <- true.
// expected-error@-1:9 {{a goal condition '<: ...' (Jason-ER) is not supported by the embedded profile: not implemented yet}}
+!er2 <- true.
  { +!sub <- true. }
// expected-error@-1:5 {{sub-plans '{ ... }' after a plan (Jason-ER) is not supported by the embedded profile: not implemented yet}}
+tail[a | T] <- .print(T).
// expected-error@-1:11 {{an annotation list with a tail '[... | T]' is not supported by the embedded profile: not implemented yet}}
+!testf <- ?(count(_) & ready).
// expected-error@-1:12 {{a test goal on a formula '?(count(_) & ready)' is not supported by the embedded profile: not implemented yet}}
+!ruleterm <- X = { r :- count(0) }; .print(X).
// expected-error@-1:19 {{a rule as a term '{ ... :- ... }' is not supported by the embedded profile: rules are fixed at compile time}}
{ begin omc(g, f, p) }
// expected-error@-1:1 {{the goal pattern '{ begin omc(...) }' is not supported by the embedded profile: not implemented yet}}
+!p.
{ end }
{ begin frob(x) }
// expected-error@-1:9 {{unknown directive 'begin frob'}}
{ end }
+!lib <- .wait(done); .log(info, x); .map.put(M, k, v); .df_register(s).
// expected-error@-1:16 {{'.wait' for a formula is not supported by the embedded profile: not implemented yet; '.wait(ms)', and '.wait({+b(X)}, ...)' for a belief's change or a goal's, are compiled}}
// expected-error@-2:38 {{internal action '.map.put' is not supported by the embedded profile: not implemented yet}}
// expected-error@-3:57 {{internal action '.df_register' is not supported by the embedded profile: one agent runs per program}}
+!files <- .list_files(".", L).
// expected-error@-1:12 {{internal action '.list_files' is not supported by the embedded profile: it needs a file system or a logger}}
+!fn2 : count(N) & count(.count(count(_))) & math.sum([N * 2, 1]) > math.max([1, -N]) <- true.
// expected-error@-1:26 {{arithmetic function '.count/1' is not supported by the embedded profile: in a rule, or in a context outside a relation, the query it counts is not compiled yet}}
// expected-error@-2:56 {{an expression in the list given to 'math.sum' is not supported by the embedded profile: its elements are not evaluated one by one yet}}
// expected-error@-3:82 {{an expression in the list given to 'math.max' is not supported}}
+!fn3 <- X = ~math.abs(-1); .print(X, math.sqrt(4)[exact]).
// expected-error@-1:14 {{a negated or annotated function call '~math.abs(-1)' is not supported by the embedded profile: Jason rejects it}}
// expected-error@-2:39 {{a negated or annotated function call 'math.sqrt(4)[exact]' is not supported}}
+!belief_of_formula <- +(count(1) & ready); -X = 1.
// expected-error@-1:24 {{'+' of a formula '(count(1) & ready)' is not supported by the embedded profile: only a literal can be a belief}}
// expected-error@-2:45 {{'-' of a formula 'X = 1' is not supported}}
+!plan_as_formula <- { +!x <- y }.
// expected-error@-1:22 {{a formula that is no literal, goal or relation '{ +!x <- y }' is not supported by the embedded profile: Jason runs it as an environment action}}
+!nested_group <- ((.print(a); .print(b)); .print(c)).
// expected-error@-1:19 {{a formula that is no literal, goal or relation '((.print(a); .print(b)); .print(c))' is not supported}}
+!logic <- count(0) & ready; not ready; [a].
// expected-error@-1:12 {{a formula that is no literal, goal or relation 'count(0) & ready' is not supported by the embedded profile: Jason runs it as an environment action; write a relation, or test it with 'if'}}
// expected-error@-2:30 {{a formula that is no literal, goal or relation 'not ready'}}
// expected-error@-3:41 {{a formula that is no literal, goal or relation '[a]'}}
