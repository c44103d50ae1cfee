// Declared budgets the bounds must meet, and malformed declarations.
{ budget(intentions, 1) }
// expected-error@-1:3 {{the agent needs 3 intentions, more than the budget of 1}}
{ budget(ram_bytes, 64) }
// expected-error@-1:3 {{the agent needs 116 bytes of RAM, more than the budget of 64}}
{ budget(ram_byte, 512) }
// expected-error@-1:10 {{unknown budget 'ram_byte'; expected ram_bytes, intentions, events, stack_depth or beliefs; did you mean 'ram_bytes'?}}
{ capacity(seen, 3) }
// expected-error@-1:3 {{expected '{ capacity(name/arity, N) }' with N a positive integer}}
{ budget(events, 0) }
// expected-error@-1:3 {{expected '{ budget(name, N) }' or '{ budget(cycles(phase), N) }' with N a positive integer}}
!start.
+!start <- !!w(1); !!w(2); !!w(3).
+!w(N) <- .print(N).
