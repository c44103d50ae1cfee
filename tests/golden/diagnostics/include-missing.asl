// A missing included file is an error at the include, with the folders
// looked in and the chain of includes in notes; a JaCaMo template is left
// out with a warning (and the same chain).
{ include("include/includes-missing.asl") }
// expected-note@-1:1 {{includes-missing.asl' is included here}}
// expected-note@-2:1 {{includes-missing.asl' is included here}}
// expected-note@-3:1 {{includes-missing.asl' is included here}}
// expected-note@-4:1 {{includes-missing.asl' is included here}}
+!g.
