// A rule that counts down (docs/bounds.md, "rule solver"): fact/2's
// recursive clause calls fact(N - 1, G) after 'N > 0', so only N >= 1
// recurses and each call passes one less; the only other call passes 5.
// The calls are fact(5) .. fact(1), which recurse, and fact(0), answered by
// the stored fact: (5 - 1) / 1 + 2 = 6 nested.
// expect: rule_depth = 6
// expect-no-warnings
fact(0, 1).
fact(N, F) :- N > 0 & fact(N - 1, G) & F = N * G.
!main.
+!main : fact(5, F) <- .print(F).
