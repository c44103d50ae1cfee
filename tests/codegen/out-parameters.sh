#!/usr/bin/env bash
# codegen.out-parameters: actions and user internal actions with `out`
# parameters (out-parameters.asi) called through the C prototypes of the
# header, run with a C environment (out-parameters-env.c) on both targets,
# and with the stub environment, which writes 0 to every out parameter.
# The expected lines are derived in out-parameters.asl.
# Usage: out-parameters.sh ASLC SOURCE_DIR
source "$(dirname "$0")/lib.sh"
need "$CC" "$NODE"

agent=$here/out-parameters.asl
interface=$here/out-parameters.asi

# The prototypes, exactly: an out parameter is a pointer.
if aslc_quiet compile "$agent" --interface "$interface" --emit=header -o "$tmp/agent.h"; then
  for prototype in 'bool aslc_action_read_distance(int32_t \*arg0);' \
    'bool aslc_action_lookup(const char \* arg0, int32_t \*arg1);' \
    'bool aslc_action_scale(float arg0, float \*arg1);' \
    'bool aslc_internal_mylib_dist(int32_t arg0, int32_t arg1, int32_t \*arg2);'; do
    if grep -qx "$prototype" "$tmp/agent.h"; then
      pass "header declares '${prototype//\\/}'"
    else
      fail "header lacks '${prototype//\\/}'"
    fi
  done
  # The environment compiles against it without a warning.
  if "$CC" -std=c11 -Wall -Wextra -Werror -I"$tmp" -I"$root/targets/harness" -c "$here/out-parameters-env.c" \
    -o "$tmp/env.o" 2>"$tmp/cc.err"; then
    pass "out-parameters-env.c compiles against the header with -Wall -Wextra -Werror"
  else
    fail "out-parameters-env.c does not compile against the header:"
    head -n 10 "$tmp/cc.err"
  fi
else
  fail "aslc compile --emit=header failed"
fi

# run_agent LABEL EXPECTED ARGS...: `aslc run` must exit 0 with exactly the
# lines of EXPECTED ('|'-separated) on stdout.
run_agent() {
  local label=$1 expected=$2
  shift 2
  tr '|' '\n' <<<"$expected" >"$tmp/expected"
  (cd "$tmp" && "$aslc" run "$agent" --interface "$interface" "$@" >"$tmp/stdout" 2>"$tmp/stderr")
  check_eq "$label: exit status" "$?" 0
  check_same_file "$label: stdout" "$tmp/expected" "$tmp/stdout" || head -n 5 "$tmp/stderr"
}

expected="gap 15|length 6|scaled 1.5|third 7 is 18 from 25|dist(1, 5) is not 3|bound 4|no more readings"
for target in host rp2040; do
  run_agent "C environment ($target)" "$expected" --env "$here/out-parameters-env.c" --target "$target"
done
run_agent "stub environment" "gap 0|length 0|scaled 0" --env stub
if grep -q "dropped an intention" "$tmp/stderr"; then
  pass "stub environment: mylib.dist(0, 0, 18) fails, and the intention is dropped"
else
  fail "stub environment: no 'dropped an intention' warning on stderr"
fi
finish
