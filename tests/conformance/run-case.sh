#!/usr/bin/env bash
# Runs one conformance case and checks it against what its header derives.
#
#   run-case.sh ASLC CASE.asl TARGET [tables]
#
# With `tables`, the case is run with 600 more plans for goals it never
# posts: a large agent, whose simple steps and plans code generation keeps
# in tables (codegen/Emitter.cpp), must behave as the small one does.
#
# 1. `ASLC run CASE.asl --target TARGET --stats stats.json --max-cycles 100000`
#    runs in a fresh temporary folder; its stdout must equal CASE.out byte for
#    byte (a diff is printed otherwise) and its exit status must be 0, or N
#    if the case has a `// expect-exit: N` line.
# 2. `ASLC analyze CASE.asl --target TARGET --format json` gives the static
#    bounds; every observed maximum in stats.json (intention_stack_depth,
#    intentions, events, beliefs) must be <= its bound, and equal to it for
#    the keys of a `// tight: key1 key2` line. On the RP2040 the analysis
#    uses the emulator's cycle table (`--timing emulator`; but for the
#    tables), and the cycles
#    rp2040js counts for each phase, and the stack of one reasoning cycle,
#    must be within their latency bounds too.
#
# A case with a `// name: NAME` line runs as the agent NAME (`--name`):
# Jason's runner names its agent, and `.my_name` answers that name.
#
# A case names the features it needs in a `// features: a, b, c` line. If
# the environment variable ASLC_CONFORMANCE_UNSUPPORTED (a comma-separated
# list of feature tags) names one of them, the case is skipped: exit 77.
#
# Exit status: 0 pass, 1 fail, 77 skipped, 2 usage error.
set -uo pipefail

if [[ $# -ne 3 && ! ($# -eq 4 && $4 == tables) ]]; then
  echo "usage: run-case.sh ASLC CASE.asl TARGET [tables]" >&2
  exit 2
fi
aslc=$1
case_file=$2
target=$3
tables=${4:-}

if [[ ! -f $case_file ]]; then
  echo "FAIL: no such case: $case_file"
  exit 1
fi
# Absolute paths: the agent runs in a temporary folder.
case_file=$(cd "$(dirname "$case_file")" && pwd)/$(basename "$case_file")
if [[ $aslc == */* ]]; then
  if [[ ! -x $aslc ]]; then
    echo "FAIL: not an executable: $aslc"
    exit 1
  fi
  aslc=$(cd "$(dirname "$aslc")" && pwd)/$(basename "$aslc")
fi
name=$(basename "$case_file" .asl)
expected=${case_file%.asl}.out
label="$name ($target${tables:+, tables})"

# The first line of the header that starts with PREFIX, without the prefix.
header() {
  local line
  line=$(grep -m 1 -E "^// $1:" "$case_file") || return 0
  line=${line#"// $1:"}
  echo "$line"
}

features=$(header features | tr ',' ' ')
if [[ -z ${features// /} ]]; then
  echo "FAIL $label: no '// features:' line"
  exit 1
fi
IFS=', ' read -r -a unsupported <<<"${ASLC_CONFORMANCE_UNSUPPORTED:-}"
for feature in $features; do
  for u in ${unsupported[@]+"${unsupported[@]}"}; do
    if [[ -n $u && $u == "$feature" ]]; then
      echo "SKIP $label: needs feature '$feature' (listed in ASLC_CONFORMANCE_UNSUPPORTED)"
      exit 77
    fi
  done
done

expect_exit=$(header expect-exit | tr -d '[:space:]')
expect_exit=${expect_exit:-0}
if [[ ! $expect_exit =~ ^[0-9]+$ ]]; then
  echo "FAIL $label: bad '// expect-exit:' line"
  exit 1
fi
tight=$(header tight)

if [[ ! -f $expected ]]; then
  echo "FAIL $label: no expected output $(basename "$expected")"
  exit 1
fi

if ! command -v python3 >/dev/null 2>&1; then
  echo "FAIL $label: python3 is needed to read JSON"
  exit 1
fi

tmp=$(mktemp -d "${TMPDIR:-/tmp}/aslc-conformance.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1

if [[ -n $tables ]]; then
  # The same name (the agent's symbols come from it) in the temporary folder.
  cp "$case_file" "$name.asl" || exit 1
  awk 'BEGIN { for (k = 0; k < 600; k++) printf "+!never_posted_%d <- .print(%d).\n", k, k }' >>"$name.asl"
  case_file=$tmp/$name.asl
fi

failed=0

# --- 1. run -----------------------------------------------------------------
agent_name=$(header name | tr -d '[:space:]')
"$aslc" run "$case_file" --target "$target" --stats stats.json --max-cycles 100000 ${agent_name:+--name "$agent_name"} \
  >stdout 2>stderr
status=$?

if ! cmp -s "$expected" stdout; then
  echo "FAIL $label: stdout differs from $(basename "$expected")"
  diff -u --label expected --label actual "$expected" stdout
  failed=1
fi
if [[ $status != "$expect_exit" ]]; then
  echo "FAIL $label: exit status $status, expected $expect_exit"
  failed=1
fi
if [[ $failed != 0 && -s stderr ]]; then
  echo "--- stderr of aslc run (last 40 lines):"
  tail -n 40 stderr
fi

# --- 2. observed maxima against the static bounds ---------------------------
if [[ ! -f stats.json ]]; then
  if [[ $expect_exit == 0 ]]; then
    echo "FAIL $label: aslc run wrote no stats.json"
    failed=1
  fi
else
  # On the RP2040 the latency bound too, from the emulator's cycle table:
  # the run counts the same cycles (the phases' own code). Not for the
  # tables yet: their code has paths LLVM made unreachable, which the
  # latency analysis cannot tell from a fall off the end.
  timing=()
  [[ $target == rp2040 && -z $tables ]] && timing=(--timing emulator)
  "$aslc" analyze "$case_file" --target "$target" "${timing[@]}" --format json >analysis.json 2>analysis.err
  astatus=$?
  if [[ $astatus != 0 ]]; then
    echo "FAIL $label: aslc analyze exited with $astatus"
    cat analysis.err
    failed=1
  elif ! python3 - "$tight" "${timing[*]}" <<'EOF'
import json, sys
tight = sys.argv[1].split()
timed = sys.argv[2] != ""
keys = ["intention_stack_depth", "intentions", "events", "beliefs"]
ok = True
def fail(message):
    global ok
    print("FAIL: " + message)
    ok = False
try:
    stats = json.load(open("stats.json"))
    bounds = json.load(open("analysis.json"))
except (OSError, ValueError) as e:
    print("FAIL: cannot read JSON: %s" % e)
    sys.exit(1)
def integer(value):
    return isinstance(value, int) and not isinstance(value, bool)
for k in tight:
    if k not in keys:
        fail("unknown key '%s' in the '// tight:' line" % k)
for k in keys:
    o, b = stats.get(k), bounds.get(k)
    if not integer(o):
        fail("stats.json has no integer '%s'" % k)
    elif not integer(b):
        fail("the analysis has no integer bound '%s'" % k)
    elif o > b:
        fail("%s observed %d exceeds the static bound %d" % (k, o, b))
    elif k in tight and o != b:
        fail("%s observed %d, but the bound %d is marked tight" % (k, o, b))
    else:
        print("  %-22s observed %d, bound %d%s" % (k, o, b, " (tight)" if k in tight else ""))
if timed:
    bound, seen = bounds.get("cycles", {}), stats.get("cycles", {})
    for k in ("belief_update", "plan_selection", "intention_step"):
        b, o = bound.get(k, {}).get("cycles"), seen.get(k)
        if not isinstance(b, (int, float)) or not isinstance(o, (int, float)):
            fail("no %s cycles in %s" % (k, "stats.json" if o is None else "the analysis"))
        elif o > b:
            fail("%s took %d cycles, over the latency bound %d" % (k, o, b))
        else:
            print("  %-22s observed %d, bound %d cycles" % (k, o, b))
    # The stack of one reasoning cycle; its bound is the same from the
    # decoded prologues and from LLVM's frame records.
    b, o = bound.get("stack", {}), seen.get("stack", {}).get("bytes")
    if not integer(o) or not integer(b.get("bytes")) or not 0 < o <= b["bytes"]:
        fail("stack: observed %s bytes, bound %s" % (o, b.get("bytes")))
    elif b["bytes"] != b.get("recorded_bytes"):
        fail("stack bound %d bytes, but LLVM's frame records give %s" % (b["bytes"], b.get("recorded_bytes")))
    else:
        print("  %-22s observed %d, bound %d bytes" % ("stack", o, b["bytes"]))
sys.exit(0 if ok else 1)
EOF
  then
    echo "FAIL $label: observed maxima exceed the static bounds"
    failed=1
  fi
fi

[[ $failed == 0 ]] && echo "ok $label"
exit $failed
