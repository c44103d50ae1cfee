// .setof(T, Q, L) in plan bodies, as Jason 3.3.2 runs it (jason.stdlib.setof:
// the instances of T go into a TreeSet, so L is sorted in Jason's order of
// terms, Term.compareTo, without duplicates): duplicates from two rule
// clauses (.findall keeps them), a mix of numbers, strings, lists, atoms,
// structures and a negated atom, structures, no solution, a bound L.
// features: print, library, rules, compound-binding
//
// Derivation:
//   c(X): 200 and 100 (initial beliefs last first, each to the front),
//     sorted                                                -> c: [100,200]
//   twice(X): the first clause 1, 2, 3, the second 2, 3     -> without duplicates: [1,2,3]
//   .findall over the same                                  -> findall keeps them: [1,2,3,2,3]
//   m(X): numbers by value, then strings, lists, then literals by functor
//     name (atoms are literals of no arguments, fewer arguments first,
//     then argument by argument), ~n after the positive ones
//                                                           -> sorted: [1,1.5,"s",a,b,f(1),f(2),~n]
//   n(X): the lists first, [] before [x]; then f(1,1) before f(2): argument
//     by argument, 1 < 2 decides before the arity would
//                                                           -> lists: [[],[x],f(1,1),f(2)]
//   p(Y) over v(Y)                                          -> structures: [p(1),p(2),p(3)]
//   v(X) & X > 5: none                                      -> empty: []
//   a bound [1, 2, 3] unifies                               -> bound: holds
// Expected stdout: the nine right-hand sides above, in order.
// Bounds: m holds 8 beliefs of at most 2 cells: 8 x 3 + 1 = 25 cells.
c(100).
c(200).
m(b).
m(1).
m("s").
m(f(2)).
m(a).
m(1.5).
m(~n).
m(f(1)).
n([x]).
n(f(1, 1)).
n(f(2)).
n([]).
v(1).
v(2).
v(3).
twice(X) :- v(X).
twice(X) :- v(X) & X > 1.
!go.
+!go <-
    .setof(X, c(X), L1);
    .print("c: ", L1);
    .setof(T, twice(T), L2);
    .print("without duplicates: ", L2);
    .findall(T, twice(T), L3);
    .print("findall keeps them: ", L3);
    .setof(M, m(M), L4);
    .print("sorted: ", L4);
    .setof(N, n(N), L5);
    .print("lists: ", L5);
    .setof(p(Y), v(Y), L6);
    .print("structures: ", L6);
    .setof(V, v(V) & V > 5, L7);
    .print("empty: ", L7);
    .setof(T, twice(T), [1, 2, 3]);
    .print("bound: holds").
