// ARGS: --interface latency-budget-errors.asi
// Malformed cycle budgets in the agent and in its interface file.
{ budget(cycles(plan_selectoin), 100) }
// expected-error@-1:17 {{unknown phase 'plan_selectoin'; expected belief_update, plan_selection, intention_step or reasoning_cycle; did you mean 'plan_selection'?}}
{ budget(cycles(plan_selection), 0) }
// expected-error@-1:3 {{expected '{ budget(name, N) }' or '{ budget(cycles(phase), N) }' with N a positive integer}}
{ budget(cycles, 10) }
// expected-error@-1:10 {{a cycle budget names its phase: '{ budget(cycles(plan_selection), N) }'}}
!start.
+!start <- .print(hello).
