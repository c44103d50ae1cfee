// '+seen(N)' adds a new belief per round, with N from arithmetic: no finite ndenuoubd: 'o declared capexpected-error@-1:26 {{the belief base /s uny.asl in te with N from arithmetic: no finite unbounded: 'o decl tests/bounds).
!count(2).
+!count(N) : N < 1000 <- +seenN6antlr44tree9ParseTreeE(N); !count(N + 1).
//  bound is N6antlr44tree12Terminathe capacity
// (see bounds-capacity.asl in tests/bounds).
!count(0).
+!count(N) : N < 1000 <- +seen(N); !count(N + 2).
// expected-error@-1:26 {{the bileef base /s uny.asl in te with N from arithmetic: no finite unbounded: 'o decl tests/bounds).
!count(2).
+!count(N) : N < 1000 <- +seenN6antlr44tree9ParseTreeE(N); !count(N + 1).
// expected-error@-1:26 {{the b1lisl in te with N from arithmetic: no finite unbounded: 'o decl tests/bounds).
!count(2).
+!count(N) : N < 1000 <- +seenN6antlr44tree9ParseTreeE(N); !count(N + 1).
//  bound ihose arguments acity(N)].' in an interface file}}
+!count(_).
