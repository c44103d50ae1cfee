// Without an interface the agent has no environment, as Jason runs an
// agent without one: no belief changes from outside, so a context that
// needs a belief the agent never adds can never hold, and a plan for such a
// belief never runs. Each warning says why in a note. Goals are checked as
// with an interface.
!start.
+!start : door_open & window_open <- forward; if (alarm) { !!panic }.
// expected-warning@-1:11 {{this context can never hold: 'door_open/0' is never added, is no percept, no initial belief and no rule head}}
// expected-warning@-2:51 {{this context can never hold: 'alarm/0' is never added, is no percept, no initial belief and no rule head}}
// expected-warning@-3:62 {{no plan handles goal 'panic'}}
// expected-note@* {{no interface is given, so no belief comes from an environment (declare percepts with --interface FILE.asi or --board)}}
// expected-note@* {{no interface is given, so no belief comes from an environment (declare percepts with --interface FILE.asi or --board)}}
+door_open <- forward.
// expected-warning@-1:1 {{this plan can never run: nothing posts '+door_open/0'}}
// expected-note@* {{no interface is given, so no belief comes from an environment (declare percepts with --interface FILE.asi or --board)}}
-window_open : alarm <- stop.
// expected-warning@-1:1 {{this plan can never run: nothing posts '-window_open/0'}}
// expected-warning@-2:16 {{this context can never hold: 'alarm/0' is never added, is no percept, no initial belief and no rule head}}
// expected-note@* {{no interface is given, so no belief comes from an environment (declare percepts with --interface FILE.asi or --board)}}
// expected-note@* {{no interface is given, so no belief comes from an environment (declare percepts with --interface FILE.asi or --board)}}
+!unused <- stop.
// expected-warning@-1:1 {{this plan can never run: nothing posts '+!unused/0'}}
+?unused_test(_).
// expected-warning@-1:1 {{this plan can never run: nothing posts '+?unused_test/1'}}
