#!/usr/bin/env bash
# codegen.two-agents: two different agents in one host program.
#
# agent-a.asl (--name a) and agent-b.asl (--name b) are compiled for the
# host, with their headers, and linked with two-agents-main.c. The link must
# succeed (every runtime function and storage object is internal to its
# object: no duplicate symbols), and the program's stdout must equal
# two-agents.out, derived by hand from the per-agent derivations in the two
# .asl files. a prints in its steps 1, 3, 4, 5 and b in its steps 1, 3, 5;
# the main program steps a, then b, in each round:
#   round 1: a -> a: 1       b -> b: 1
#   round 2: a waits (+seen) b waits (!count(2))
#   round 3: a -> a: 2       b -> b: 2
#   round 4: a -> a: 3       b waits (!count(3))
#   round 5: a -> a: 4, idle b -> b: done 3, idle
# then one line per agent: idle after 5 steps, and its maxima (see the .asl
# files). The program exits with 0 when both agents became idle.
# Usage: two-agents.sh ASLC SOURCE_DIR
source "$(dirname "$0")/lib.sh"
need "$CC"

built=1
for agent in a b; do
  for kind in obj header; do
    out=$tmp/$agent.o
    [[ $kind == header ]] && out=$tmp/$agent.h
    if ! aslc_quiet compile "$here/agent-$agent.asl" --target host --name "$agent" --emit "$kind" -o "$out"; then
      fail "aslc compile agent-$agent.asl --emit $kind failed"
      built=0
    fi
  done
done
((built)) || finish

if "$CC" -std=c11 -Wall -Wextra -Werror -pedantic -I"$tmp" "$here/two-agents-main.c" "$tmp/a.o" "$tmp/b.o" \
  -o "$tmp/two-agents" >"$tmp/link.log" 2>&1; then
  pass "a.o and b.o link into one program"
else
  fail "building the two-agent program failed:"
  cat "$tmp/link.log"
  finish
fi

"$tmp/two-agents" >"$tmp/stdout" 2>"$tmp/stderr"
status=$?
check_eq "exit status of the two-agent program" "$status" 0
check_same_file "stdout (two-agents.out)" "$here/two-agents.out" "$tmp/stdout"
if [[ -s $tmp/stderr ]]; then
  fail "unexpected stderr: $(head -n 5 "$tmp/stderr")"
fi
finish
