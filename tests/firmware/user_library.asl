// A user internal action on the robot (tests/firmware/check_user_library.py):
// mylib.dist(3, 10, S) binds S = |3 - 10| = 7, so the motors are set to 7;
// mylib.dist(7, 7, 1) writes 0, not 1, so the second plan fails before it
// sets them to 9, and its failure plan sets them to 4.
!go.
+!go <- mylib.dist(3, 10, S); set_motors(S, S); !again.
+!again <- mylib.dist(7, 7, 1); set_motors(9, 9).
-!again <- set_motors(4, 4).
