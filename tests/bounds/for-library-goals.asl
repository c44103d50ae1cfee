// A `for` loop over internal actions keeps as many solutions as the
// actions can give (docs/bounds.md, "Loop bounds"; analysis/LibraryGoals.cpp).
// L holds [a, b, c]: 7 cells (three CONS cells, three atoms, the []). X, an
// element of it, has 7 - 2 = 5 cells; I one. The variables take 7 + 5 + 1
// = 13 cells. `.member(X, L)` has at most (7 - 1) / 2 = 3 solutions: its
// loop keeps a state cell and 3 x 5 cells, 16; `.range(I, 1, 4)` has 4, of
// one cell each: 1 + 4 = 5. The frame: 13 + 16 + 5 = 34 cells.
// RAM: state 32 + one event (8, no arguments) + one intention (4 + one
// frame of 8 + 34 x 8 = 280, so 284) + its run queue entry (4) = 328 bytes.
// expect: frame_cells = 34
// expect: intention_stack_depth = 1
// expect: intentions = 1
// expect: events = 1
// expect: ram_bytes = 328
// expect-no-warnings
!go.
+!go <- L = [a, b, c]; for (.member(X, L)) { .print(X) }; for (.range(I, 1, 4)) { .print(I) }.
