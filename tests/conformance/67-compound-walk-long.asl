// A trigger takes apart a list of ten integers ('+!walk([E | R])'), well
// inside the 32 cells a term may hold, walking it by tail recursion as
// 48-list-recursion does with a shorter list.
// features: print, subgoal, tail-recursion, compound-binding
// tight: intention_stack_depth intentions events beliefs
//
// Derivation (one intention). Every poster of !walk passes the list
// ground, so '!walk(R)' is a tail call: +!main plus one walking frame.
//   !walk([1, .., 10])   E = 1, R = [2,..,10]     -> 1
//   ... one element per call                     -> 2 .. 10
//   !walk([])            the empty plan
//   .print(done)                                 -> done
// Expected stdout:
//   1
//   2
//   3
//   4
//   5
//   6
//   7
//   8
//   9
//   10
//   done
!main.
+!main <- !walk([1, 2, 3, 4, 5, 6, 7, 8, 9, 10]); .print(done).
+!walk([]).
+!walk([E | R]) <- .print(E); !walk(R).
