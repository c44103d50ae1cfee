#!/usr/bin/env bash
# codegen.run-exit-codes: the exit statuses of `aslc run` that
# `aslc run --help` documents, and where its output goes: stdout carries
# exactly the lines the agent prints, the run summary goes to stderr.
#   0  run-idle.asl becomes idle (host and rp2040)
#   4  run-loop.asl, a tail-recursive loop, with --max-cycles 5 (both): the
#      message names the limit, its value and the flag that raises it
#   3  run-fault.asl exceeds its declared belief capacity (both)
#   1  run-errors.asl has a syntax error: nothing runs, stdout is empty
#   2  --target bogus: a usage error, stdout is empty
# The expected stdout and cycle counts are derived in each .asl file.
# Usage: run-exit-codes.sh ASLC SOURCE_DIR
source "$(dirname "$0")/lib.sh"

# The documented statuses, read from the help text itself: if the help
# changes, this test must be looked at again.
help=$("$aslc" run --help 2>&1)
documented=$(tr '\n' ' ' <<<"$help" | tr -s ' ')
for text in "0 the agent became idle or halted" "1 errors in the input" "2 usage error" \
  "3 the agent stopped with a fault" "4 a run limit reached (--max-cycles, --max-time)"; do
  if [[ $documented == *"$text"* ]]; then
    pass "aslc run --help documents '$text'"
  else
    fail "aslc run --help does not document '$text'"
  fi
done

# run_case LABEL STATUS STDOUT STDERR_REGEX ARGS...: runs `aslc run ARGS`;
# its exit status must be STATUS, its stdout exactly the lines of STDOUT
# (separated by '|', empty for no output) and its stderr must match the
# extended regex STDERR_REGEX.
run_case() {
  local label=$1 status=$2 stdout=$3 stderr_re=$4
  shift 4
  local expected=$tmp/expected
  if [[ -n $stdout ]]; then tr '|' '\n' <<<"$stdout" >"$expected"; else : >"$expected"; fi
  (cd "$tmp" && "$aslc" run "$@" >"$tmp/stdout" 2>"$tmp/stderr")
  local actual=$?
  check_eq "$label: exit status" "$actual" "$status"
  check_same_file "$label: stdout" "$expected" "$tmp/stdout"
  if grep -Eq -- "$stderr_re" "$tmp/stderr"; then
    pass "$label: stderr matches /$stderr_re/"
  else
    fail "$label: stderr does not match /$stderr_re/:"
    head -n 10 "$tmp/stderr"
  fi
}

for target in host rp2040; do
  if [[ $target == rp2040 ]]; then need "$NODE"; fi
  run_case "idle ($target)" 0 "a1|a2|b1" \
    '^aslc run: run_idle idle after 3 reasoning cycles' "$here/run-idle.asl" --target "$target"
  run_case "loop, --max-cycles 5 ($target)" 4 "tick|tick|tick" \
    '^aslc run: stopped: the limit of 5 reasoning cycles was reached \(raise it with --max-cycles N\)$' \
    "$here/run-loop.asl" --target "$target" --max-cycles 5
  # The summary line of that run.
  if grep -Eq '^aslc run: run_loop still running after 5 reasoning cycles' "$tmp/stderr"; then
    pass "loop ($target): the summary says 'still running after 5 reasoning cycles'"
  else
    fail "loop ($target): no summary 'still running after 5 reasoning cycles' on stderr"
  fi
  run_case "fault ($target)" 3 "add 0|add 1" \
    '^aslc run: run_fault fault after 5 reasoning cycles' "$here/run-fault.asl" --target "$target"
  if grep -q "belief capacity" "$tmp/stderr"; then
    pass "fault ($target): stderr names the fault (a belief capacity is reached)"
  else
    fail "fault ($target): stderr does not name the belief-capacity fault"
  fi
done

run_case "errors in the input" 1 "" "run-errors.asl:4:[0-9]+: error: " "$here/run-errors.asl"
run_case "usage error (--target bogus)" 2 "" "bogus" "$here/run-idle.asl" --target bogus
finish
