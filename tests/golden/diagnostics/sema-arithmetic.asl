// The operands of arithmetic must be numbers (as in Jason, div and mod take
// floats too: 7.5 div 2 is (int) 7.5 / 2 = 3, 7 mod 2.0 is 1.0); a wrong
// operand is reported once, at the operand, with a note when it came
// through a variable. Numbers of unknown kind are accepted.
!start(2).
+!start(N) <-
    A = "ten" + 1;
    // expected-error@-1:9 {{argument 1 of operator '+' must be number, not string}}
    B = 7.5 div 2;
    C = 7 mod 2.0;
    D = f(x) * 2;
    // expected-error@-1:9 {{argument 1 of operator '*' must be number, not term}}
    E = -north;
    // expected-error@-1:10 {{argument 1 of operator '-' must be number, not atom}}
    F = "s";
    // expected-note@-1:5 {{'F' is bound to a string here}}
    G = (F div 2) mod 3;
    // expected-error@-1:10 {{argument 1 of operator 'div' must be number, not string}}
    H = N div 2 + N mod 3 + N ** 2 + N / 4;
    .print(A, B, C, D, E, G, H).
