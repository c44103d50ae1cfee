// Variable rooms (docs/bounds.md, "Variable rooms"). The events of sum/2
// carry, as first argument, the constant [1,2,3] and the T that
// '!sum(T, S + H)' posts. '+!sum([H | T], S)' matches its pattern against
// each: against [1,2,3] (7 cells: three CONS cells, three numbers, the [])
// H takes 1 and T the rest [2,3], 5 cells; against the posted T, a variable,
// H and T each take T's room less the rest of the pattern ('[H | T]': its
// CONS cell and the other variable, one cell at least): 5 - 2 = 3. So H = 3,
// T = 5, S = 1: the frame of that plan is 9 cells, the largest
// ('+!sum([], S)': 1). Events carry at most 7 + 1 = 8 cells (the initial
// goal; '!sum(T, S + H)' posts 5 + 1).
// T is ground at every '!sum' (every poster passes the first argument
// ground), so the last formula is a tail call: the stack stays at 1.
// RAM: state 32 + one event (8 + 8 x 8 = 72) + one intention (4 + one frame
// of 8 + 9 x 8 = 80, so 84) + its run queue entry (4) = 192 bytes.
// expect: frame_cells = 9
// expect: event_cells = 8
// expect: intention_stack_depth = 1
// expect: intentions = 1
// expect: events = 1
// expect: ram_bytes = 192
// expect-no-warnings
!sum([1, 2, 3], 0).
+!sum([], S) <- .print(S).
+!sum([H | T], S) <- !sum(T, S + H).
