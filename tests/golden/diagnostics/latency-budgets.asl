// ARGS: --interface latency-budgets.asi
// Cycle budgets are checked on the rp2040 object, as the memory budgets
// are on the bounds: each phase over its budget is an error at the budget,
// with the calls on its worst path in a note.
{ budget(cycles(intention_step), 4000) }
// expected-error@-1:3 {{the intention_step phase needs up to}}
// expected-note@* {{aslc_action_go 5000 (declared)}}
!start.
+!start : ready <- go; !start.
+!start <- rest; !start.
