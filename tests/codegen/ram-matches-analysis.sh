#!/usr/bin/env bash
# codegen.ram-matches-analysis: the RAM an agent object reserves is what
# `aslc analyze` reports (docs/abi.md: "their sum is its ram_bytes").
#
# For the maze agent (with its board) and every tests/conformance/*.asl, on
# both targets:
#  - the sizes of the object's writable data sections (.data, .bss and any
#    other allocated, writable section) add up to `ram_bytes` of
#    `aslc analyze --format json --target T`, exactly;
#  - every symbol in those sections is one of the agent's storage objects:
#    PREFIX_state, PREFIX_events, PREFIX_run_queue, PREFIX_intentions,
#    PREFIX_beliefs_N, PREFIX_solver (rules); and there are no common symbols (state outside any
#    section). LLVM's global optimizer may split an internal storage object
#    into pieces named PREFIX_events.1, PREFIX_events.2, ... (scalar
#    replacement of a global): such pieces are accepted as parts of their
#    object, and reported in a note, because docs/abi.md promises one array
#    per structure.
# On the host the object is position-independent: constant tables that hold
# pointers sit in .data.rel.ro, which is writable only while the dynamic
# loader relocates it and is read-only afterwards (RELRO). Those are
# relocated constants, not agent state, so .data.rel.ro* is left out of the
# sum and of the symbol check.
#
# A conformance program `aslc compile` rejects is skipped only if every error
# is `codegen-unsupported` (a feature not compiled yet) or if `aslc analyze`
# rejects it too (then there is no ram_bytes to compare); fewer than 20
# programs checked on both targets is a failure.
# Usage: ram-matches-analysis.sh ASLC SOURCE_DIR
source "$(dirname "$0")/lib.sh"

# check_one ID FILE.asl TARGET PREFIX [ARGS...]: writes its findings to
# $tmp/ID.log and its verdict (checked, skipped or failed) to $tmp/ID.verdict.
check_one() {
  local id=$1 file=$2 target=$3 prefix=$4
  shift 4
  local log=$tmp/$id.log object=$tmp/$id.o label
  label="$(basename "$file") ($target)"
  {
    if ! "$aslc" compile "$file" "$@" --target "$target" --name "$prefix" -o "$object" \
      --diagnostics-format=json 2>"$tmp/$id.err"; then
      local codes
      codes=$(grep -o '"severity":"error","code":"[^"]*"' "$tmp/$id.err" | sed 's/.*"code":"\([^"]*\)"/\1/' | sort -u | tr '\n' ' ')
      if [[ $codes == "codegen-unsupported " ]]; then
        echo "skip $label: not compiled yet (codegen-unsupported)"
        echo skipped >"$tmp/$id.verdict"
      elif ! "$aslc" analyze "$file" "$@" --target "$target" --format json >/dev/null 2>&1; then
        echo "skip $label: rejected by the analysis too (${codes% }): no ram_bytes"
        echo skipped >"$tmp/$id.verdict"
      else
        echo "FAIL $label: aslc compile rejects it (${codes% }) but aslc analyze accepts it:"
        head -n 5 "$tmp/$id.err"
        echo failed >"$tmp/$id.verdict"
      fi
      return
    fi
    local ram
    ram=$("$aslc" analyze "$file" "$@" --target "$target" --format json 2>/dev/null | json_int ram_bytes)
    if [[ -z $ram ]]; then
      echo "FAIL $label: aslc analyze gives no ram_bytes"
      echo failed >"$tmp/$id.verdict"
      return
    fi
    local ok=1 sum=0 index name size flags counted="" writable=" "
    while read -r index name size flags; do
      [[ $flags == *W* && $flags == *A* ]] || continue
      if [[ $name == .data.rel.ro* ]]; then continue; fi
      sum=$((sum + size))
      counted+="$name=$size "
      writable+="$index "
    done < <(sections "$object")
    if [[ $sum != "$ram" ]]; then
      echo "FAIL $label: writable sections ${counted:-none} sum to $sum bytes, ram_bytes is $ram"
      ok=0
    fi
    local type bind ndx sym storage="^${prefix}_(state|events|run_queue|intentions|solver|wake_times|beliefs_[0-9]+)(\\.[0-9]+)?\$" objects=0 pieces=""
    while read -r type bind ndx sym; do
      if [[ $ndx == COM ]]; then
        echo "FAIL $label: common symbol '$sym' (storage outside the object's sections)"
        ok=0
        continue
      fi
      [[ $writable == *" $ndx "* ]] || continue
      [[ $type == SECTION || $sym == \$* ]] && continue # section and ARM mapping symbols
      if [[ $sym =~ $storage ]]; then
        objects=$((objects + 1))
        [[ -n ${BASH_REMATCH[2]} ]] && pieces+="$sym "
      else
        echo "FAIL $label: '$sym' ($type $bind) is in a writable section but is not agent storage"
        ok=0
      fi
    done < <(symbols "$object")
    if ((ram > 0 && objects == 0)); then
      echo "FAIL $label: no storage object symbols (${prefix}_state, ...) found"
      ok=0
    fi
    if [[ -n $pieces ]]; then
      echo "note $label: storage split into pieces by the optimizer: $pieces"
    fi
    if ((ok)); then
      echo "ok $label: ${counted:-none}= $sum = ram_bytes; $objects storage objects"
      echo checked >"$tmp/$id.verdict"
    else
      echo failed >"$tmp/$id.verdict"
    fi
  } >"$log" 2>&1
}

jobs_max=$(nproc 2>/dev/null || echo 4)
ids=()
start() {
  while (($(jobs -rp | wc -l) >= jobs_max)); do wait -n; done
  check_one "$@" &
  ids+=("$1")
}

for target in rp2040 host; do
  # The default prefix is the file's base name: 'maze'.
  start "maze-$target" "$root/examples/maze/maze.asl" "$target" maze --board pololu-3pi-2040
done
n=0
for file in "$root"/tests/conformance/*.asl; do
  n=$((n + 1))
  for target in rp2040 host; do
    start "c$n-$target" "$file" "$target" "conf$n"
  done
done
wait

checked_both=0
for id in "${ids[@]}"; do
  cat "$tmp/$id.log"
  verdict=$(cat "$tmp/$id.verdict" 2>/dev/null || echo failed)
  case $verdict in
    checked) pass "$id" ;;
    skipped) ;;
    *) fail "$id" ;;
  esac
done
for ((k = 1; k <= n; ++k)); do
  if [[ $(cat "$tmp/c$k-rp2040.verdict" 2>/dev/null) == checked && $(cat "$tmp/c$k-host.verdict" 2>/dev/null) == checked ]]; then
    checked_both=$((checked_both + 1))
  fi
done
if ((checked_both >= 20)); then
  pass "$checked_both conformance programs checked on both targets (at least 20)"
else
  fail "only $checked_both conformance programs checked on both targets, at least 20 are required"
fi
for target in rp2040 host; do
  [[ $(cat "$tmp/maze-$target.verdict" 2>/dev/null) == checked ]] || fail "the maze agent was not checked on $target"
done
finish
