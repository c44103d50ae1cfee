#!/usr/bin/env bash
# `**` is Math.pow computed in doubles (runtime/src/math.c): only a program
# that raises to a power may import the ARM run-time ABI's double routines
# (__aeabi_d*, several KB of flash from libgcc); arithmetic with + - * /
# div mod, floats included, needs single precision only.
source "$(dirname "$0")/lib.sh"

printf '!main.\n+!main <- X = 1.5 + 2; Y = X * 3 - 7 / 2; Z = 7 mod 2 + 7.5 mod 2 + 9 div 2; .print(X, Y, Z).\n' >"$tmp/plain.asl"
printf '!main.\n+!main <- X = 2 ** 0.5; .print(X).\n' >"$tmp/power.asl"
for name in plain power; do
  if ! aslc_quiet compile "$tmp/$name.asl" --target rp2040 -Os -o "$tmp/$name.o"; then
    fail "$name: aslc compile failed"
    continue
  fi
  doubles=$(symbols "$tmp/$name.o" | awk '$3 == "UND" && $4 ~ /^__aeabi_d/ {print $4}' | sort | tr '\n' ' ')
  if [[ $name == plain ]]; then
    check_eq "plain: double routines imported" "${doubles:-none}" "none"
  elif [[ -n $doubles ]]; then
    pass "power: imports $doubles"
  else
    fail "power: no double routine imported (the test would not notice them elsewhere)"
  fi
done
finish
