// A plan with no body achieves its goal at once: the caller of '!g' goes
// on with the formula after it, and a '!!k' whose plan is empty starts an
// intention that ends in the same step. An empty plan takes no stack slot.
// features: print, subgoal, context
// tight: intention_stack_depth
//
// Derivation (one intention, main, at most one frame deep):
//   adopt !main; '!g' posts +!g and main waits
//   +!g: the empty plan applies, g is achieved at once, main goes on
//   .print("after g")                                    -> after g
//   '!h(2)': 2 > 1, the empty plan applies, main goes on
//   '!!k': when its event is taken the empty plan applies; nothing runs
//   .print("done")                                       -> done
// Expected stdout:
//   after g
//   done
!main.
+!main <- !g; .print("after g"); !h(2); !!k; .print("done").
+!g.
+!h(X) : X > 1.
+!k.
