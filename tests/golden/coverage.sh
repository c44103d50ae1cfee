#!/usr/bin/env bash
# Fails when a diagnostic kind declared in support/DiagnosticKinds.def is
# produced by no test. A kind counts as tested when a golden diagnostics test
# (diagnostics/ with `aslc check`, codegen/ with `aslc compile`) emits it
# (its expectations are checked there), or when a robustness test
# asserts its code with `expect_code CODE`.
set -euo pipefail
aslc=$1
root=$2
cd "$root/tests/golden/diagnostics"

seen=$(mktemp)
trap 'rm -f "$seen"' EXIT
for test in *.asl; do
  args=()
  first=$(head -n 1 "$test")
  if [[ $first =~ ^//\ ARGS:\ (.*)$ ]]; then read -r -a args <<<"${BASH_REMATCH[1]}"; fi
  "$aslc" check --diagnostics-format=json "${args[@]}" "$test" 2>&1 >/dev/null |
    grep -o '"code":"[^"]*"' | cut -d'"' -f4 >>"$seen" || true
done
for test in ../codegen/*.asl; do
  args=()
  first=$(head -n 1 "$test")
  if [[ $first =~ ^//\ ARGS:\ (.*)$ ]]; then read -r -a args <<<"${BASH_REMATCH[1]}"; fi
  (cd ../codegen && "$aslc" compile --diagnostics-format=json --target host -o /dev/null "${args[@]}" "$test") 2>&1 >/dev/null |
    grep -o '"code":"[^"]*"' | cut -d'"' -f4 >>"$seen" || true
done
grep -ho 'expect_code [a-z0-9-]*' "$root"/tests/robustness/*.sh 2>/dev/null | cut -d' ' -f2 >>"$seen" || true

missing=0
for code in $(sed -n 's/^DIAG([A-Za-z0-9]*, *[A-Za-z]*, *"\([^"]*\)".*/\1/p' "$root/support/DiagnosticKinds.def"); do
  if ! grep -qx "$code" "$seen"; then
    echo "diagnostic kind '$code' is not exercised by any test"
    missing=1
  fi
done
total=$(grep -c '^DIAG(' "$root/support/DiagnosticKinds.def")
[[ $missing == 0 ]] && echo "all $total diagnostic kinds are tested"
exit $missing
