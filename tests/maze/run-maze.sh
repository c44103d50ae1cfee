#!/usr/bin/env bash
# Runs an agent in the simulated line maze and checks the run.
#
#   run-maze.sh ASLC AGENT.asl MAZE.txt TARGET OUTDIR [CHECKS...]
#
# `ASLC run AGENT.asl --board pololu-3pi-2040 --env maze --maze MAZE.txt
# --target TARGET --summary OUTDIR/summary.json --picture OUTDIR/picture.svg`
# runs with OUTDIR (emptied first) holding everything it wrote. Checks:
#   --walk WALKER     the summary matches `WALKER MAZE.txt --check` (path,
#                     reached_goal, action counts: the left-hand-rule walk)
#   --exit N          the exit status (default 0)
#   --stdout FILE     stdout equals FILE byte for byte
#   --path JSON       the summary's "path" is JSON (spaces ignored)
#   --reached BOOL    the summary's "reached_goal" is BOOL
#   --picture no      do not require the picture (by default it must be
#                     written and be an SVG document)
# Exit status: 0 pass, 1 fail, 2 usage error.
set -uo pipefail

if [[ $# -lt 5 ]]; then
  echo "usage: run-maze.sh ASLC AGENT.asl MAZE.txt TARGET OUTDIR [CHECKS...]" >&2
  exit 2
fi
aslc=$1 agent=$2 maze=$3 target=$4 out=$5
shift 5
walker= expect_exit=0 expect_stdout= expect_path= expect_reached= check_picture=yes
while [[ $# -gt 0 ]]; do
  [[ $# -ge 2 ]] || { echo "run-maze.sh: $1 needs a value" >&2; exit 2; }
  case $1 in
    --walk) walker=$2 ;;
    --exit) expect_exit=$2 ;;
    --stdout) expect_stdout=$2 ;;
    --path) expect_path=$2 ;;
    --reached) expect_reached=$2 ;;
    --picture) check_picture=$2 ;;
    *) echo "run-maze.sh: unknown check $1" >&2; exit 2 ;;
  esac
  shift 2
done
label="$(basename "$agent" .asl) on $(basename "$maze") ($target)"

# A stale summary or picture from an earlier run must not make this one pass.
rm -rf "$out" && mkdir -p "$out" || exit 1
summary=$out/summary.json picture=$out/picture.svg

"$aslc" run "$agent" --board pololu-3pi-2040 --env maze --maze "$maze" --target "$target" \
  --summary "$summary" --picture "$picture" >"$out/stdout" 2>"$out/stderr"
status=$?

failed=0
if [[ $status != "$expect_exit" ]]; then
  echo "FAIL $label: exit status $status, expected $expect_exit"
  failed=1
fi
if [[ -n $expect_stdout ]] && ! cmp -s "$expect_stdout" "$out/stdout"; then
  echo "FAIL $label: stdout differs from $(basename "$expect_stdout")"
  diff -u --label expected --label actual "$expect_stdout" "$out/stdout"
  failed=1
fi

if [[ ! -s $summary ]]; then
  echo "FAIL $label: no summary written"
  failed=1
else
  if [[ -n $walker ]]; then
    "$walker" "$maze" --check "$summary" || { echo "FAIL $label: not the left-hand-rule walk"; failed=1; }
  fi
  compact=$(tr -d ' \n\t\r' <"$summary")
  if [[ -n $expect_path && $compact != *"\"path\":${expect_path// /}"[,}]* ]]; then
    echo "FAIL $label: the summary's path is not $expect_path"
    failed=1
  fi
  if [[ -n $expect_reached && $compact != *"\"reached_goal\":$expect_reached"[,}]* ]]; then
    echo "FAIL $label: the summary's reached_goal is not $expect_reached"
    failed=1
  fi
  for key in reached_goal path reasoning_cycles actions sim_time_s phases; do
    [[ $compact == *"\"$key\":"* ]] || { echo "FAIL $label: the summary has no \"$key\""; failed=1; }
  done
fi

if [[ $check_picture == no ]]; then
  :
elif [[ ! -s $picture ]]; then
  echo "FAIL $label: no picture written"
  failed=1
else
  start=$(tr -d ' \n\t\r' <"$picture" | head -c 5)
  if [[ $start != "<svg"* && $start != "<?xml" ]] || ! grep -q '</svg>' "$picture"; then
    echo "FAIL $label: the picture is not an SVG document (starts with '$(head -c 40 "$picture")')"
    failed=1
  fi
fi

if [[ $failed != 0 ]]; then
  echo "--- output in $out; stderr of aslc run (last 30 lines):"
  tail -n 30 "$out/stderr"
else
  echo "ok $label"
fi
exit $failed
