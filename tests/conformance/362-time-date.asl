// .time, .date and system.time, as Jason 3.3.2 runs them (jason.stdlib.time,
// date, jason.functions.time): the hour, minute, second and millisecond of
// the day, the year, month (from 1) and day, and the milliseconds of the
// clock. Jason reads the wall clock and aslc its program's clock (under
// `aslc run` a simulated one from 1970-01-01), so only ranges and the time
// a .wait takes are printed. A bound argument that differs fails the action.
// features: print, subgoal, failure, if, functions, library, wait, clock
//
// Derivation:
//   .time(H, M, S): 0..23, 0..59, 0..59             -> a time of day
//   .time(H2, M2, S2, MS): MS in 0..999              -> with milliseconds
//   .date(Y, Mo, D): Y >= 1970, Mo 1..12, D 1..31    -> a date
//   system.time before and after .wait(250): at least 250 ms apart (and
//   less than a second)                              -> system.time went on by the wait
//   !no_such_hour: .time(24, _, _) fails, the -! plan runs
//                                                    -> no hour 24
// Expected stdout: the five right-hand sides above, in order.
!go.
+!go <-
    .time(H, M, S);
    if (H >= 0 & H <= 23 & M >= 0 & M <= 59 & S >= 0 & S <= 59) { .print("a time of day") };
    .time(H2, M2, S2, MS);
    if (MS >= 0 & MS <= 999 & H2 >= 0 & H2 <= 23) { .print("with milliseconds") };
    .date(Y, Mo, D);
    if (Y >= 1970 & Mo >= 1 & Mo <= 12 & D >= 1 & D <= 31) { .print("a date") };
    T1 = system.time;
    .wait(250);
    T2 = system.time;
    if (T2 - T1 >= 250 & T2 - T1 < 1000) { .print("system.time went on by the wait") };
    !no_such_hour.
+!no_such_hour <- .time(24, _, _); .print("hour 24").
-!no_such_hour <- .print("no hour 24"); .stopMAS.
