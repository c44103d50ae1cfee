// ARGS: --interface out-parameters.asi
// Out parameters of type int and float are compiled; an atom or a string
// the C code returned would have to be kept in a store of names made at run
// time, which the program does not have: an error naming the argument.
!go.
+!go <- read_distance(D); name_of(D, A); label(L); .print(A, L).
// expected-error@-1:38 {{an 'out' parameter of type 'atom' is not compiled yet: a name the C code returns would need a store of names made at run time; int and float are compiled}}
// expected-error@-2:48 {{an 'out' parameter of type 'string' is not compiled yet}}
