// Variable rooms (docs/bounds.md, "Variable rooms"). The list [1,2,3] is 7
// cells: three CONS cells, three numbers and the []. '+!sum([H | T], S)'
// meets the events of sum/2, whose first argument carries at most 7 cells:
// H and T each get 7 less the rest of the pattern '[H | T]' (its CONS cell
// and the other variable, one cell at least) = 5; S gets 1. The frame of
// that plan is 5 + 5 + 1 = 11 cells, the largest ('+!sum([], S)': 1).
// '!sum(T, S + H)' posts T (5 cells) and a number: events carry at most
// 7 + 1 = 8 cells (the initial goal).
// T is ground at every '!sum' (every poster passes the first argument
// ground), so the last formula is a tail call: the stack stays at 1.
// RAM: state 32 + one event (8 + 8 x 8 = 72) + one intention (4 + one frame
// of 8 + 11 x 8 = 96, so 100) + its run queue entry (4) = 208 bytes.
// expect: frame_cells = 11
// expect: event_cells = 8
// expect: intention_stack_depth = 1
// expect: intentions = 1
// expect: events = 1
// expect: ram_bytes = 208
// expect-no-warnings
!sum([1, 2, 3], 0).
+!sum([], S) <- .print(S).
+!sum([H | T], S) <- !sum(T, S + H).
