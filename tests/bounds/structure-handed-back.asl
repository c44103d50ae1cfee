// A structure handed back (docs/bounds.md, "Variable rooms"). The events of
// swap/2 carry pair(a,b) (3 cells) and P, unbound when posted. In
// '+!swap(pair(A, B), Q)', A and B get 3 less the rest of 'pair(A, B)' (2)
// = 1 each. Q may be unbound (not every poster passes it ground), and
// 'pair(B, A)' is ground before the '=' (A and B come from an argument
// every poster passes ground): Q gets its 3 cells. The plan's answer, its
// trigger at the end, is pair(a,b) and Q: 3 + 3 cells; '!swap(.., P)' takes
// it, and P, unbound there, gets 3. Frames: swap 1 + 1 + 3 = 5, main 3.
// Events: the goal swap carries 3 + 3 (P counted at its room) = 6 cells.
// RAM: state 32 + one event (8 + 6 x 8 = 56) + one intention of two frames
// (4 + 2 x (8 + 5 x 8) = 100) + its run queue entry (4) = 192 bytes.
// expect: frame_cells = 5
// expect: event_cells = 6
// expect: intention_stack_depth = 2
// expect: ram_bytes = 192
// expect-no-warnings
!main.
+!main <- !swap(pair(a, b), P); .print(P).
+!swap(pair(A, B), Q) <- Q = pair(B, A).
