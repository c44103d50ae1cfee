// Annotations on beliefs, as Jason keeps them: an agent's own beliefs carry
// source(self); a query's annotations must be a subset of the belief's;
// '+b[a]' on a held belief adds the annotations it lacks (its event carries
// just those); '-b[a]' removes a and source(self), and the belief goes when
// no source is left; a belief from another source stays after '-b'.
// features: print, beliefs, annotations, belief-plans, if
// tight: intention_stack_depth intentions
//
// Derivation (one intention, '+' and '-' plans run on top of it):
//   at(home)[since(0)] is held as at(home)[since(0),source(self)]; its
//   initial +at event has no relevant plan ('+at(P)[visited]' needs visited).
//   ?at(P)[source(S)]          P = home, S = self            -> home self
//   ?at(home)[since(T)]        T = 0                         -> since 0
//   +at(home)[visited]         adds visited; event +at(home)[visited]
//                              runs '+at(P)[visited]'        -> visited home
//   +at(home)[visited]         nothing new: no change, no event
//   ?at(home)[visited, source(Who)]  Who = self              -> by self
//   -at(home)[visited]         removes visited and source(self): no source
//                              is left, the belief goes; '-at(P)' runs -> gone home
//   at(_) does not hold                                      -> none
//   +friend(bob)[source(alice)]  names its source: no source(self)
//   ?friend(F)[source(A)]      F = bob, A = alice            -> bob from alice
//   -friend(bob)               is -friend(bob)[source(self)]: not a subset
//                              of [source(alice)], nothing changes
//   friend(bob) holds                                        -> still bob
// Expected stdout:
//   home self
//   since 0
//   visited home
//   by self
//   gone home
//   none
//   bob from alice
//   still bob
at(home)[since(0)].
!main.
+!main <-
    ?at(P)[source(S)];
    .print(P, " ", S);
    ?at(home)[since(T)];
    .print("since ", T);
    +at(home)[visited];
    +at(home)[visited];
    ?at(home)[visited, source(Who)];
    .print("by ", Who);
    -at(home)[visited];
    if (at(_)) { .print("still here") } else { .print("none") };
    +friend(bob)[source(alice)];
    ?friend(F)[source(A)];
    .print(F, " from ", A);
    -friend(bob);
    if (friend(bob)) { .print("still ", bob) } else { .print("forgotten") }.
+at(P)[visited] <- .print("visited ", P).
-at(P) <- .print("gone ", P).
