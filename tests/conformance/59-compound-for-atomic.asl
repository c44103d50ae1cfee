// A for loop over beliefs holding structures, whose own variables only
// ever meet atomic values: 'for (item(f(N, _)))' visits the items in
// belief order and N is an integer at each solution (the documented limit
// is about loop variables that can hold structures; N cannot).
// features: print, beliefs, for, compound-binding
// tight: intention_stack_depth intentions events beliefs
//
// Derivation (one intention). item/1 = [f(1,[a]), f(2,g(b))] (source
// order); +item(f(3, [c, d])) goes to the front:
//   for (item(f(N, _)))    N = 3, 1, 2                -> n 3, n 1, n 2
//   .print(done)                                      -> done
// Expected stdout:
//   n 3
//   n 1
//   n 2
//   done
item(f(1, [a])).
item(f(2, g(b))).
!go.
+!go <-
    +item(f(3, [c, d]));
    for (item(f(N, _))) { .print("n ", N) };
    .print(done).
