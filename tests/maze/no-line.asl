// follow_segment facing no line fails, and the agent sees the failure.
// On dead-end.txt (S--+, and apart from it G--+, a line the robot cannot
// reach; the simulation refuses a node on no segment) the first follow_segment
// drives from S to the dead end at (0,3); the second, with no turn in
// between, has no line ahead: it fails, so +!go fails and -!go prints
//   no line ahead
// (the print after the second follow_segment never runs). Then the agent is
// idle without having reached G: exit status 6. Path: S (0,0), then (0,3).
!go.
+!go <- follow_segment; follow_segment; .print("past the dead end").
-!go <- .print("no line ahead").
