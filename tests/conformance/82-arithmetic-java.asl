// Jason evaluates every arithmetic operator on Java doubles: '**' is
// Math.pow, 'mod' is Java's % (the dividend's sign, NaN for a zero
// divisor), 'div' is (int) x / (int) y. aslc computes on 32-bit values, so
// the cases are ones whose double and float results print alike.
// features: print, arithmetic
// tight: intention_stack_depth
//
// Derivation (one intention, one .print per formula):
//   9 ** 0.5 = Math.sqrt(9) = 3.0, printed 3; 4 ** -0.5 = 0.5;
//   8 ** (1 / 3): 1/3 is 0.333..., Math.pow gives 2.0, printed 2;
//   (0 - 8) ** 0.5 is NaN (no real root); 0 ** -0.5 is Infinity   -> 3 0.5 2 NaN Infinity
//   7.5 mod 2 = 1.5; -7.5 mod 2 = -1.5 (the dividend's sign);
//   7 mod 0 = 7.0 % 0.0 = NaN; 5.5 mod 0.25 = 0.0, printed 0       -> 1.5 -1.5 NaN 0
//   7.9 div 2 = 7 / 2 = 3; -7.9 div 2.5 = -7 / 2 = -3;
//   1.0e20 div 3: (int) 1e20 is 2147483647, / 3 = 715827882        -> 3 -3 715827882
//   X = 2.25 ** 0.5 binds 1.5; X * 2 = 3.0, printed 3               -> 1.5 3
// Expected stdout:
//   3 0.5 2 NaN Infinity
//   1.5 -1.5 NaN 0
//   3 -3 715827882
//   1.5 3
!main.
+!main <-
    .print(9 ** 0.5, " ", 4 ** -0.5, " ", 8 ** (1 / 3), " ", (0 - 8) ** 0.5, " ", 0 ** -0.5);
    .print(7.5 mod 2, " ", -7.5 mod 2, " ", 7 mod 0, " ", 5.5 mod 0.25);
    .print(7.9 div 2, " ", -7.9 div 2.5, " ", 1.0e20 div 3);
    X = 2.25 ** 0.5;
    .print(X, " ", X * 2).
