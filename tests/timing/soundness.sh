#!/usr/bin/env bash
# timing.soundness.*: the latency bound holds in the emulator. The most
# cycles rp2040js counts for one phase in the agent object's own code
# (aslc run --target rp2040 --stats: `cycles`) is at most the bound
# `aslc analyze --timing emulator` computes (`cycles.KEY.cycles`), and, for
# the maze agent, the silicon bound is at least the emulator's. Prints the ratio bound /
# observed per phase (the tightness), which for the maze agent must be at
# most 1.5. The same for the stack of one
# reasoning cycle (`cycles.stack.bytes`), whose bound must also be the same
# from the decoded prologues and from LLVM's frame records.
#   maze:        the maze agent on every example maze
#   bounds:      every program of tests/bounds (each must be bounded: a
#                program without a bound fails); the conformance cases
#                check theirs in tests/conformance/run-case.sh
# Usage: soundness.sh ASLC SOURCE_DIR maze|bounds
set -euo pipefail
aslc=$1
root=$2
suite=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$root"
failed=0

# compare NAME BOUNDS_PREFIX STATS [TIGHTNESS]: observed <= emulator bound
# (<= silicon bound, where that was computed), and with TIGHTNESS the
# emulator bound at most that many times the observed figure.
compare() {
  python3 - "$2.emulator.json" "$2.silicon.json" "$3" "$1" "${4:-0}" <<'PY' || failed=1
import json, os, sys
emulator, stats = json.load(open(sys.argv[1])), json.load(open(sys.argv[3]))
silicon = json.load(open(sys.argv[2])) if os.path.exists(sys.argv[2]) else None  # the maze leg only
name, ok, tightness = sys.argv[4], True, float(sys.argv[5])
observed = stats.get("cycles", {})
for key in ("belief_update", "plan_selection", "intention_step"):
    bound, seen = emulator["cycles"][key]["cycles"], observed.get(key)
    high = silicon["cycles"][key]["cycles"] if silicon else bound
    if seen is None:
        print(f"FAIL {name} {key}: no observed cycles in the stats"); ok = False; continue
    verdict = "ok" if seen <= bound <= high and (not tightness or bound <= tightness * seen) else "FAIL"
    ok &= verdict == "ok"
    print(f"{verdict} {name} {key}: observed {seen:.0f} <= bound {bound:.0f} (ratio {bound / max(seen, 1):.2f})"
          + (f"; silicon {high:.0f}" if silicon else ""))
# The stack: observed <= bound, and the bound is the same from the decoded
# prologues and from LLVM's frame records, under either table.
stack, seen = emulator["cycles"]["stack"], observed.get("stack", {}).get("bytes")
same = stack["bytes"] == stack["recorded_bytes"] == (silicon or emulator)["cycles"]["stack"]["bytes"]
verdict = "ok" if seen is not None and 0 < seen <= stack["bytes"] and same else "FAIL"
ok &= verdict == "ok"
print(f"{verdict} {name} stack: observed {seen} <= bound {stack['bytes']} bytes (LLVM's records: {stack['recorded_bytes']})")
sys.exit(0 if ok else 1)
PY
}

# bounds PREFIX AGENT...: the bounds of each model of $models in
# PREFIX.MODEL.json.
bounds() {
  local prefix=$1
  shift
  for model in $models; do
    if ! "$aslc" analyze "$@" --timing $model --format json >"$prefix.$model.json" 2>"$prefix.err"; then
      echo "FAIL $*: no $model bound: $(grep error "$prefix.err" | head -n 1)"
      return 1
    fi
  done
}

# The maze leg checks that the silicon bound is at least the emulator's;
# elsewhere that follows from the tables (timing.CycleTables.
# SiliconIsNeverFasterThanTheEmulator: no row is faster), so only the
# emulator bound, which observation checks, is computed.
models="emulator silicon"
[[ $suite == maze ]] || models=emulator
if [[ $suite == maze ]]; then
  agent=(examples/maze/maze.asl --board pololu-3pi-2040)
  bounds "$tmp/maze" "${agent[@]}" || exit 1
  for maze in examples/maze/mazes/*.txt; do
    name=$(basename "$maze" .txt)
    if ! "$aslc" run "${agent[@]}" --target rp2040 --env maze --maze "$maze" --stats "$tmp/$name.json" \
        >/dev/null 2>"$tmp/$name.err"; then
      # A maze the robot does not solve still measures its phases.
      grep -q "aslc run: maze" "$tmp/$name.err" || { echo "FAIL $name: the run failed"; cat "$tmp/$name.err"; failed=1; continue; }
    fi
    # The issue's target for the maze agent: each bound within 1.5 times
    # the most observed.
    compare "$name" "$tmp/maze" "$tmp/$name.json" 1.5
  done
else
  # Every program: one that loses its bound fails. A bounds test's first
  # line may give arguments (`// ARGS: ...`, as tests/bounds/check-bounds.sh
  # reads it); coarse-count's actions have no declarations, so it cannot be
  # compiled (it tests the analysis alone).
  folder=tests/$suite
  bounded=$(cd "$folder" && ls *.asl | sed 's/\.asl$//' | grep -vx coarse-count)
  for name in $bounded; do
    case_file=$folder/$name.asl
    args=()
    if [[ $(head -n 1 "$case_file") =~ ^//\ ARGS:\ (.*)$ ]]; then read -r -a args <<<"${BASH_REMATCH[1]}"; fi
    bounds "$tmp/$name" "$case_file" "${args[@]}" --target rp2040 || { failed=1; continue; }
    # Some cases stop at a fault or a limit on purpose; their phases still count.
    "$aslc" run "$case_file" "${args[@]}" --target rp2040 --env stub --stats "$tmp/$name.stats.json" --max-cycles 100000 \
      >/dev/null 2>&1 || true
    [[ -s $tmp/$name.stats.json ]] || { echo "FAIL $name: the run left no statistics"; failed=1; continue; }
    compare "$name" "$tmp/$name" "$tmp/$name.stats.json"
  done
fi
exit $failed
