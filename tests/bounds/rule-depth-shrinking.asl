// How deep a recursive rule nests (docs/bounds.md, "Rule recursion").
// len/2's recursive clause passes T, a proper part of its first argument
// [_ | T]: each recursive call gets 2 cells fewer (the clause's head
// argument takes 3 cells, T 1). The only other call passes [a, b, c]
// ground: 7 cells (1 per element and per list cell, 1 for the []). The
// calls are len([a, b, c]), len([b, c]), len([c]) (each matches the
// recursive clause: at least 3 cells) and len([]): 4 nested, and the bound
// is (7 - 3) / 2 + 2 = 4.
// expect: rule_depth = 4
// expect: intention_stack_depth = 1
// expect-no-warnings
len([], 0).
len([_ | T], N) :- len(T, M) & N = M + 1.
!main.
+!main : len([a, b, c], N) <- .print(N).
