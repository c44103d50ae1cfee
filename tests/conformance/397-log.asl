// .log(level, args...), as Jason 3.3.2 runs it (jason.stdlib.log): the
// arguments written as .print writes them (strings without quotes), logged
// at the level: `info` is shown on the console (here, the agent's output),
// `fine`, `finer` and `finest` are below the default level and show
// nothing; each is one formula (the other intention's lines interleave with
// them one by one).
// features: print, library
//
// Derivation (one formula per cycle; !b's intention starts in cycle 2,
// after !a's has run twice):
//   1 A: log info "a1 " 1                  -> a1 1
//   2 A: log fine (nothing)
//   3 B: print b1                          -> b1
//   4 A: log info with a structure, an atom -> a2 f(x) y
//   5 B: print b2                          -> b2
//   6 A: log finest (nothing)
//   7 B: print b3                          -> b3
//   8 A: print a3                          -> a3
//   9 B: print b4                          -> b4
!a.
!b.
+!a <- .log(info, "a1 ", 1); .log(fine, "hidden"); .log(info, "a2 ", f(x), " ", y); .log(finest, hidden); .print(a3).
+!b <- .print(b1); .print(b2); .print(b3); .print(b4).
