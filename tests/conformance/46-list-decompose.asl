// Lists bound to variables: '[H | T]' splits a list bound to a variable
// (T gets the rest, a list), a list is stored in a belief and read back by
// a test goal (seen/1 has a declared capacity: one), and '==' compares lists
// element by element.
// features: print, constraint, beliefs, test-goal, compound-binding
//
// Derivation (one intention, Jason prints lists as [a,b] without spaces):
//   L = [a, b, c]               binds L = [a,b,c]
//   [H | T] = L                 binds H = a, T = [b,c]
//   .print(H, " ", T)                                     -> a [b,c]
//   [_, S | R] = L              binds S = b, R = [c]
//   .print(S, " ", R)                                     -> b [c]
//   [A | B] = R                 binds A = c, B = []
//   .print(A, " ", B)                                     -> c []
//   +seen(T)                    adds seen([b,c])
//   ?seen(Q)                    binds Q = [b,c]
//   Q == [b, c] holds, Q == [c, b] does not               -> same
//   .print(Q)                                             -> [b,c]
// Expected stdout:
//   a [b,c]
//   b [c]
//   c []
//   same
//   [b,c]
{ capacity(seen/1, 1) }
!go.
+!go <-
    L = [a, b, c];
    [H | T] = L;
    .print(H, " ", T);
    [_, S | R] = L;
    .print(S, " ", R);
    [A | B] = R;
    .print(A, " ", B);
    +seen(T);
    ?seen(Q);
    if (Q == [b, c] & not Q == [c, b]) { .print("same") } else { .print("different") };
    .print(Q).
