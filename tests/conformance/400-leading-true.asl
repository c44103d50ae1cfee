// A plan body that starts with `true`, as Jason 3.3.2's parser reads it:
// the first formula goes when it is `true` (AS2JavaParser, plan()), so
// `+!g <- true.` is an empty plan and `<- true; f` is `<- f`. Recorded from
// Jason. (A later `true` stays: Jason runs it as an environment action.)
// features: print
//
// Derivation: !a runs an empty plan, then !b prints, then !c prints twice
//                                              -> b, c1, c2
// Expected stdout: the right-hand side above, one per line.
// tight: intentions events
!start.
+!start <- !a; !b; !c.
+!a <- true.
+!b : true <- true; .print("b").
+!c <- true; .print("c1"); .print("c2").
