# Shared by the codegen.* test scripts (sourced, not run): argument checks,
# a temporary folder, failure counting and ELF helpers built on readelf.
#
# Every script is run as: SCRIPT.sh ASLC SOURCE_DIR, where ASLC is the
# aslc executable and SOURCE_DIR the top of the source tree. Tools come from
# the environment the CMakeLists.txt sets (READELF, ARM_OBJDUMP, CC,
# LLVM_AS, NODE); each falls back to its usual name.
set -uo pipefail

if [[ $# -lt 2 ]]; then
  echo "usage: $(basename "$0") ASLC SOURCE_DIR" >&2
  exit 2
fi
aslc=$1
root=$2
if [[ $aslc == */* ]]; then
  aslc=$(cd "$(dirname "$aslc")" && pwd)/$(basename "$aslc")
fi
root=$(cd "$root" && pwd)
here=$root/tests/codegen
if [[ ! -x $aslc ]]; then
  echo "FAIL: not an executable: $aslc"
  exit 1
fi

READELF=${READELF:-readelf}
ARM_OBJDUMP=${ARM_OBJDUMP:-arm-none-eabi-objdump}
CC=${CC:-cc}
LLVM_AS=${LLVM_AS:-llvm-as-19}
NODE=${NODE:-node}

# Fails the test at once if a tool is missing: a missing tool must not look
# like a passing check.
need() {
  local tool
  for tool in "$@"; do
    if ! command -v "$tool" >/dev/null 2>&1; then
      echo "FAIL: '$tool' is not installed (scripts/setup.sh installs it)"
      exit 1
    fi
  done
}
need "$READELF"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/aslc-codegen.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT

failures=0
checks=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
  checks=$((checks + 1))
}
pass() {
  echo "ok: $*"
  checks=$((checks + 1))
}
# check DESCRIPTION ACTUAL EXPECTED
check_eq() {
  if [[ "$2" == "$3" ]]; then pass "$1: $2"; else fail "$1: got '$2', expected '$3'"; fi
}
# check_same_file WHAT EXPECTED ACTUAL: the files are equal byte for byte
# (a diff is printed otherwise); returns 1 when they differ.
check_same_file() {
  if cmp -s "$2" "$3"; then
    pass "$1 is as expected"
    return 0
  fi
  fail "$1 differs:"
  diff -u --label expected --label actual "$2" "$3"
  return 1
}
finish() {
  if ((checks == 0)); then
    echo "FAIL: no check ran"
    exit 1
  fi
  if ((failures > 0)); then
    echo "$failures of $checks checks failed"
    exit 1
  fi
  echo "all $checks checks passed"
  exit 0
}

# Runs aslc with its stderr in $tmp/aslc.err; prints that stderr if it fails.
# Returns aslc's exit status.
aslc_quiet() {
  "$aslc" "$@" 2>"$tmp/aslc.err"
  local status=$?
  if [[ $status != 0 ]]; then
    echo "--- aslc $* exited with $status:"
    head -n 20 "$tmp/aslc.err"
  fi
  return $status
}

# The sections of an ELF file, one a line: INDEX NAME SIZE FLAGS, with SIZE
# in decimal and FLAGS the letters of readelf's Flg column ('-' for none).
sections() {
  "$READELF" -SW "$1" | sed -n 's/^ *\[ *\([0-9][0-9]*\)\] /\1 /p' |
    while read -r index name type addr off size es flags rest; do
      [[ $index == 0 ]] && continue
      [[ $flags =~ ^[A-Za-z]+$ ]] || flags=-
      echo "$index $name $((16#$size)) $flags"
    done
}

# The symbols of an ELF file, one a line: TYPE BIND NDX NAME (no unnamed
# ones). NDX is a section index, UND, ABS or COM.
symbols() {
  "$READELF" -sW "$1" | awk '$1 ~ /^[0-9]+:$/ && NF >= 8 { print $4, $5, $7, $8 }'
}

# A top-level integer member of `aslc analyze --format json` output.
json_int() {
  grep -o "\"$1\":[0-9]*" | head -n 1 | cut -d: -f2
}
