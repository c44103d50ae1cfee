// count/2 recurses on a number, which does not shrink as a term: without a
// declaration it would be assumed 8 deep, with a warning
// (assumed-rule-depth); '{ depth(count/2, 5) }' sizes the solver for 5
// nested calls instead, and there is no warning. (count(3, R) needs 4:
// count(3), count(2), count(1), count(0).)
// expect: rule_depth = 5
// expect-no-warnings
{ depth(count/2, 5) }
count(0, done).
count(N, R) :- N > 0 & count(N - 1, R).
!main.
+!main : count(3, R) <- .print(R).
