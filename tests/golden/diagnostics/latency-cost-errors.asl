// ARGS: --interface latency-cost-errors.asi
// Malformed declared costs and cycle budgets in an interface file.
!start.
+!start : ready <- go; stop.
