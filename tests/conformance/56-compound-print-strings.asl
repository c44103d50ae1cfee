// Printing nested terms held by variables with strings inside: a string
// prints bare at the top level but keeps its double quotes inside lists
// and structures, at any depth; floats print minimally inside terms.
// features: print, constraint, compound-binding
// tight: intention_stack_depth intentions events beliefs
//
// Derivation (one intention):
//   X = msg("hello", [a, "b c", 1.5, 2.0], f("x"))
//   .print(X)                         -> msg("hello",[a,"b c",1.5,2],f("x"))
//   .print("top ", "s", [X])          -> top s[msg("hello",[a,"b c",1.5,2],f("x"))]
//   [A | B] = ["str", g("t", [""])]   A = "str", B = [g("t",[""])]
//   .print(A, B)                      -> str[g("t",[""])]
//   .print(A)                         -> str
//   S = w(A); .print(S)               -> w("str")
// Expected stdout:
//   msg("hello",[a,"b c",1.5,2],f("x"))
//   top s[msg("hello",[a,"b c",1.5,2],f("x"))]
//   str[g("t",[""])]
//   str
//   w("str")
!go.
+!go <-
    X = msg("hello", [a, "b c", 1.5, 2.0], f("x"));
    .print(X);
    .print("top ", "s", [X]);
    [A | B] = ["str", g("t", [""])];
    .print(A, B);
    .print(A);
    S = w(A);
    .print(S).
