// A tail call that passes a variable of its plan's trigger as it is: the
// context binds it (beliefs are ground), so the goal can bind nothing that
// goes back to the caller and the finished frame is dropped (constant stack).
//
//   stack: spin's frame only, replaced by each !spin(X)          -> 1 frame
// expect: intention_stack_depth = 1
!spin(a).
+!spin(X) : turns(X, N) & N > 0 <- .print(N); -+turns(X, N - 1); !spin(X).
+!spin(_).
turns(a, 3).
