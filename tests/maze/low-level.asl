// The board's lower-level API in the maze simulation (docs/maze.md): percepts
// with arguments and actions with int arguments, on host and through the
// emulator's environment link. Run on corner.txt: S east to a corner, then
// south to G. At S, facing east, the line goes on ahead and there is no exit
// to either side: sensors 0 0 1000 0 0, position 2000 (centred); the battery
// reads 4800 mV and no button is pressed. At the corner, still facing east,
// only the exit to the right (south): sensors 0 0 0 0 1000, position 4000
// (no line ahead, none to the left). Expected stdout: low-level.out.
!go.
+!go : line_position(P) & line_sensors(A, B, C, D, E) & battery_mv(V) & not button_a <-
    .print("at the start: position ", P, ", sensors ", A, " ", B, " ", C, " ", D, " ", E, ", battery ", V);
    set_motors(3000, -7000);
    set_led(1);
    follow_segment;
    !corner.
+!corner : line_position(P) & line_sensors(A, B, C, D, E) <-
    .print("at the corner: position ", P, ", sensors ", A, " ", B, " ", C, " ", D, " ", E);
    turn_right;
    follow_segment;
    stop.
