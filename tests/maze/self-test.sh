#!/usr/bin/env bash
# Checks the reference walker itself against walks derived by hand, so the
# maze tests do not rest on one reading of the spec only. Also checks that
# --check fails on a wrong summary, that a maze with a loop cannot hang the
# walker, and that a malformed maze is refused.
#   self-test.sh LEFT_HAND_WALK
set -uo pipefail
walk=$1
tmp=$(mktemp -d "${TMPDIR:-/tmp}/maze-self-test.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
failed=0

expect_walk() {  # NAME EXPECTED-JSON (the maze is in $tmp/NAME.txt)
  local actual
  actual=$("$walk" "$tmp/$1.txt")
  if [[ $actual != "$2" ]]; then
    echo "FAIL $1: walk is $actual"
    echo "      expected    $2"
    failed=1
  else
    echo "ok $1: $actual"
  fi
}

# Maze "corners" (rows and columns 0-based):
#   S at (2,0) faces north (its only segment). (0,0) is a corner: no left
#   (west), no straight, right (east) -> turn_right, heading east. (0,2) has
#   just west and east: a plain point, driven through. (0,4) is a corner:
#   left would be north, straight east, neither; right (south) -> turn_right.
#   (2,4): heading south, left is east -> turn_left. Then G at (2,7).
#   Actions: 4 follow_segment, 4 check_situation, 2 turn_right, 1 turn_left, 1 stop.
cat >"$tmp/corners.txt" <<'EOF'
+-+-+
|   |
S   +--G
EOF
expect_walk corners '[[2,0],[0,0],[0,4],[2,4],[2,7]]'

# Maze "branches":
#   S (2,0) faces east. (2,4) is a cross: left (north) -> (0,4), a dead end:
#   rotate_180, heading south. (2,4) again: heading south, left is east ->
#   (2,8), a T (west, east, south): heading east, left (north) none,
#   straight -> forward to (2,10), a dead end: rotate_180, heading west.
#   (2,8): left is south -> (4,8), a dead end: rotate_180, heading north.
#   (2,8): left is west -> (2,4): heading west, left is south -> G (4,4).
#   Actions: 10 follow_segment, 10 check_situation, 5 turn_left, 1 forward,
#   3 rotate_180, 1 stop.
cat >"$tmp/branches.txt" <<'EOF'
    +
    |
S---+---+-+
    |   |
    G   +
EOF
expect_walk branches '[[2,0],[2,4],[0,4],[2,4],[2,8],[2,10],[2,8],[4,8],[2,8],[2,4],[4,4]]'

# --check accepts the matching summary (with the hand-counted actions) and
# rejects a wrong path, a wrong reached_goal and a wrong action count.
summary() {  # PATH REACHED ROTATE_180
  printf '{"reached_goal": %s, "reasoning_cycles": 1, "sim_time_s": 1.5,\n "path": %s,\n "actions": {"follow_segment": 10, "check_situation": 10, "turn_left": 5, "forward": 1, "rotate_180": %s, "stop": 1}}\n' \
    "$2" "$1" "$3" >"$tmp/summary.json"
}
right='[[2,0],[2,4],[0,4],[2,4],[2,8],[2,10],[2,8],[4,8],[2,8],[2,4],[4,4]]'
check() {  # EXPECTED-STATUS WHAT
  "$walk" "$tmp/branches.txt" --check "$tmp/summary.json" >"$tmp/out" 2>&1
  local status=$?
  if [[ $status != "$1" ]]; then
    echo "FAIL --check on $2: exit status $status, expected $1"; cat "$tmp/out"; failed=1
  else
    echo "ok --check on $2: $(head -n 1 "$tmp/out")"
  fi
}
summary "$right" true 3; check 0 "the right summary"
summary "${right/\[2,10\]/[2,9]}" true 3; check 1 "a wrong step"
summary "${right%,\[4,4\]\]}]" true 3; check 1 "a path that stops short"
summary "$right" false 3; check 1 "reached_goal false"
summary "$right" true 2; check 1 "a wrong action count"
echo '{"path": [[2,0]]}' >"$tmp/summary.json"; check 1 "a summary without reached_goal"

# A loop, and G off the line: from S (2,7) the walk goes round the loop
# (2,4) (2,0) (0,0) (0,4) (2,4), back to S and round again, forever; the
# step limit ends it, with exit status 3.
cat >"$tmp/loop.txt" <<'EOF'
+---+
|   |
+---+--S
  G
EOF
timeout 20 "$walk" "$tmp/loop.txt" >/dev/null 2>&1
status=$?
if [[ $status != 3 ]]; then echo "FAIL loop: exit status $status, expected 3"; failed=1; else echo "ok loop: stops at the step limit"; fi

# A dangling segment is an error with its position.
printf 'S--+--\n  G\n' >"$tmp/bad.txt"
err=$("$walk" "$tmp/bad.txt" 2>&1 >/dev/null)
status=$?
if [[ $status != 2 || $err != *"1:5"* ]]; then
  echo "FAIL bad maze: exit status $status, message '$err'"; failed=1
else
  echo "ok bad maze: $err"
fi

exit $failed
