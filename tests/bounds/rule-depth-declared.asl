// count/2 counts down from a value the analysis does not know (a belief's):
// without a declaration it would be assumed 8 deep, with a warning
// (assumed-rule-depth); '{ depth(count/2, 5) }' sizes the solver for 5
// nested calls instead, and there is no warning. (count(3, R) needs 4:
// count(3), count(2), count(1), count(0).)
// expect: rule_depth = 5
// expect-no-warnings
{ depth(count/2, 5) }
count(0, done).
count(N, R) :- N > 0 & count(N - 1, R).
!main.
start(3).
+!main : start(S) & count(S, R) <- .print(R).
