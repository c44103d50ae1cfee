#!/usr/bin/env bash
# codegen.emit-kinds: what --emit and the optimization levels produce, for
# the maze agent (with its board) on both targets.
#  - --emit asm: assembly text. rp2040: Thumb (.syntax unified and .code 16
#    or .thumb), the Cortex-M0+ (.cpu cortex-m0plus), Thumb mnemonics (push,
#    bx); it assembles with arm-none-eabi-as -mcpu=cortex-m0plus. host: x86-64
#    mnemonics and registers (%rip, ret or jmp); it assembles with cc -c.
#  - --emit llvm: LLVM IR text (a ModuleID line, define ...) whose target
#    triple is thumbv6m-none-eabi (written thumbv6m-none-unknown-eabi, as
#    LLVM normalizes it) or x86_64-unknown-linux-gnu (docs/abi.md), and that
#    llvm-as accepts.
#  - -O0, -O1, -O2, -Os: each gives a relocatable ELF object for the target's
#    machine that defines maze_init, maze_step and maze_stats; on the host each
#    also links with a stub environment into a program that runs.
#  - the rp2040 object is smaller (.text) at -Os than at -O0.
# Usage: emit-kinds.sh ASLC SOURCE_DIR
source "$(dirname "$0")/lib.sh"
ARM_AS=${ARM_AS:-arm-none-eabi-as}
need "$CC" "$ARM_AS" "$LLVM_AS"

maze=("$root/examples/maze/maze.asl" --board pololu-3pi-2040 -w)

emit() { # TARGET KIND OUT [ARGS...]
  local target=$1 kind=$2 out=$3
  shift 3
  if aslc_quiet compile "${maze[@]}" --target "$target" --emit "$kind" -o "$out" "$@"; then
    return 0
  fi
  fail "aslc compile --target $target --emit $kind $* failed"
  return 1
}

has() { # LABEL FILE REGEX: the file has a line matching the regex
  if grep -Eq -- "$3" "$2"; then pass "$1"; else fail "$1: no line matches /$3/"; fi
}

# --- assembly ---------------------------------------------------------------
if emit rp2040 asm "$tmp/rp.s"; then
  has "rp2040 asm: .syntax unified" "$tmp/rp.s" '^\s*\.syntax\s+unified'
  has "rp2040 asm: Thumb code (.code 16 or .thumb)" "$tmp/rp.s" '^\s*(\.code\s+16|\.thumb)\s*$'
  has "rp2040 asm: .cpu cortex-m0plus" "$tmp/rp.s" '^\s*\.cpu\s+cortex-m0plus'
  has "rp2040 asm: Thumb instructions (push {..., lr})" "$tmp/rp.s" '^\s*push\s+\{.*lr\}'
  has "rp2040 asm: Thumb instructions (bx lr)" "$tmp/rp.s" '^\s*bx\s+lr'
  if "$ARM_AS" -mcpu=cortex-m0plus "$tmp/rp.s" -o "$tmp/rp-as.o" >"$tmp/as.log" 2>&1; then
    pass "rp2040 asm assembles with arm-none-eabi-as -mcpu=cortex-m0plus"
  else
    fail "rp2040 asm does not assemble: $(head -n 5 "$tmp/as.log")"
  fi
fi
if emit host asm "$tmp/host.s"; then
  has "host asm: x86-64 registers (%rip-relative operands)" "$tmp/host.s" '\(%rip\)'
  has "host asm: x86-64 registers (%r.., %e..)" "$tmp/host.s" '%(r[a-z0-9]+|e[a-d]x|e[sd]i)\b'
  has "host asm: x86 mnemonics (mov/lea)" "$tmp/host.s" '^\s*(mov|lea)[bwlq]?\s'
  has "host asm: x86 mnemonics (ret/jmp)" "$tmp/host.s" '^\s*(retq?|jmp)\b'
  if "$CC" -c "$tmp/host.s" -o "$tmp/host-as.o" >"$tmp/as.log" 2>&1; then
    pass "host asm assembles with $CC -c"
  else
    fail "host asm does not assemble: $(head -n 5 "$tmp/as.log")"
  fi
fi

# --- LLVM IR ----------------------------------------------------------------
for target in rp2040 host; do
  if emit "$target" llvm "$tmp/$target.ll"; then
    triple=$(sed -n 's/^target triple = "\(.*\)"$/\1/p' "$tmp/$target.ll")
    if [[ $target == rp2040 ]]; then expected='^thumbv6m-none-(unknown-)?eabi$'; else expected='^x86_64-(unknown-)?linux-gnu$'; fi
    if [[ $triple =~ $expected ]]; then
      pass "$target llvm: target triple $triple"
    else
      fail "$target llvm: target triple '$triple' does not match /$expected/"
    fi
    has "$target llvm: IR text (ModuleID)" "$tmp/$target.ll" '^; ModuleID = '
    has "$target llvm: IR text (define of maze_step)" "$tmp/$target.ll" '^define .*@maze_step\('
    if "$LLVM_AS" "$tmp/$target.ll" -o "$tmp/$target.bc" >"$tmp/llvm-as.log" 2>&1; then
      pass "$target llvm: llvm-as accepts it"
    else
      fail "$target llvm: llvm-as rejects it: $(head -n 5 "$tmp/llvm-as.log")"
    fi
  fi
done

# --- optimization levels ----------------------------------------------------
# A stub environment and a main that runs the maze for 50 cycles: every
# action succeeds, no percept holds.
{
  echo '#include "maze.h"'
  for a in follow_segment check_situation turn_left turn_right forward rotate_180 stop; do
    echo "bool aslc_action_$a(void) { return true; }"
  done
  for p in at_intersection path_left path_straight path_right goal_found; do
    echo "bool aslc_percept_$p(void) { return false; }"
  done
  echo 'void aslc_hook_write(const char *b, unsigned n) { (void)b; (void)n; }'
  echo 'void aslc_hook_phase(aslc_phase p) { (void)p; }'
  echo 'void aslc_hook_fault(const char *a, aslc_fault f) { (void)a; (void)f; }'
  echo 'void aslc_hook_dropped(const char *a, const char *g) { (void)a; (void)g; }'
  echo 'uint64_t aslc_hook_clock(void) { return 0; }'
  echo 'void aslc_hook_sleep(uint64_t w) { (void)w; }'
  echo 'uint32_t aslc_hook_random_seed(void) { return 1; }'
  echo 'int main(void) {'
  echo '  maze_init();'
  echo '  for (int k = 0; k < 50; ++k) if (maze_step() != ASLC_RUNNING) return 1;'
  echo '  return 0;'
  echo '}'
} >"$tmp/run.c"
emit host header "$tmp/maze.h" || finish

declare -A text_size
for target in rp2040 host; do
  machine="ARM"
  [[ $target == host ]] && machine="Advanced Micro Devices X86-64"
  for level in -O0 -O1 -O2 -Os; do
    object=$tmp/$target$level.o
    label="$target $level"
    emit "$target" obj "$object" "$level" || continue
    header=$("$READELF" -h "$object" 2>&1)
    type=$(sed -n 's/^ *Type: *//p' <<<"$header")
    mach=$(sed -n 's/^ *Machine: *//p' <<<"$header")
    if [[ $type == "REL (Relocatable file)" && $mach == "$machine" ]]; then
      pass "$label: relocatable ELF for $machine"
    else
      fail "$label: not a relocatable ELF for $machine (type '$type', machine '$mach')"
    fi
    defined=$(symbols "$object" | awk '$1 == "FUNC" && $2 == "GLOBAL" && $3 != "UND" { print $4 }' | sort | tr '\n' ' ')
    check_eq "$label: entry points defined" "$defined" "maze_init maze_stats maze_step "
    text_size[$target$level]=$(sections "$object" | awk '$2 == ".text" { print $3 }')
    echo "  $label: .text ${text_size[$target$level]} bytes"
    if [[ $target == host ]]; then
      if "$CC" -std=c11 -I"$tmp" "$tmp/run.c" "$object" -o "$tmp/run$level" >"$tmp/cc.log" 2>&1 && "$tmp/run$level"; then
        pass "$label: links and runs 50 cycles"
      else
        fail "$label: does not link or run: $(head -n 5 "$tmp/cc.log")"
      fi
    fi
  done
done

os=${text_size[rp2040-Os]:-}
o0=${text_size[rp2040-O0]:-}
if [[ -n $os && -n $o0 ]] && ((os < o0)); then
  pass "rp2040 .text at -Os ($os bytes) is smaller than at -O0 ($o0 bytes)"
else
  fail "rp2040 .text at -Os (${os:-?} bytes) is not smaller than at -O0 (${o0:-?} bytes)"
fi
finish
