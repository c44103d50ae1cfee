#!/usr/bin/env bash
# Bad input must never crash, hang or abort aslc.
#
#   bad-input.sh ASLC CASE
#
# Generates the input for CASE in a temporary folder, runs `aslc check` on it
# and checks what it did: the exit status (1 for errors in the input, never a
# signal), the diagnostic codes in the JSON output, and that it finished
# quickly. Every input is generated, deterministically, so nothing large is
# kept in the repository and every run sees the same bytes.
#
# ASLC_TIME_SCALE (default 1) multiplies every time limit, for slow builds
# (sanitizers, valgrind).
set -uo pipefail

if (($# != 2)); then
  echo "usage: $0 ASLC CASE" >&2
  exit 2
fi
aslc=$1
case_name=$2
# Absolute, since the cases run in a temporary folder.
if [[ $aslc == */* ]]; then aslc=$(realpath -- "$aslc"); else aslc=$(command -v -- "$aslc"); fi
if [[ ! -x $aslc ]]; then
  echo "bad-input.sh: '$aslc' is not an executable" >&2
  exit 2
fi
export LC_ALL=C

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 2

scale=${ASLC_TIME_SCALE:-1}
prefix=()  # what aslc runs under (a resource limit)
failures=0
status=0
elapsed_ms=0
run_desc=""

fail() {
  echo "FAIL [$case_name] $run_desc: $*" >&2
  failures=$((failures + 1))
}

# ---------------------------------------------------------------- generators

# `repeat N TEXT`: TEXT written N times, with no separator.
repeat() {
  local n=$1 text=$2
  ((n > 0)) || return 0
  yes -- "$text" | head -n "$n" | tr -d '\n'
}

# `bytes N SEED LOW HIGH`: N pseudo-random bytes in [LOW, HIGH], from a
# Park-Miller generator (exact in awk's doubles, so the same everywhere).
bytes() {
  local format
  format=$(awk -v n="$1" -v s="$2" -v low="$3" -v high="$4" 'BEGIN {
    for (i = 0; i < n; i++) {
      s = (s * 16807) % 2147483647
      printf "\\%03o", low + s % (high - low + 1)
    }
  }')
  # shellcheck disable=SC2059  # the format holds only octal escapes
  printf "$format"
}

# `printable N SEED`: N pseudo-random printable ASCII characters, with a
# newline every 100; quotes and brackets included, so the parser sees
# unterminated strings and unbalanced brackets.
printable() {
  awk -v n="$1" -v s="$2" 'BEGIN {
    for (i = 0; i < n; i++) {
      s = (s * 16807) % 2147483647
      printf "%c", 33 + s % 94
      if (i % 100 == 99) printf "\n"
    }
  }'
}

# `garbage_line N SEED`: one line of N characters drawn from AgentSpeak's own
# punctuation, names and spaces.
garbage_line() {
  awk -v n="$1" -v s="$2" 'BEGIN {
    chars = "abcXYZ_019 ()[]{}.,;:!?+-*/<>=&|~@\"\x27"
    m = length(chars)
    for (i = 0; i < n; i++) {
      s = (s * 16807) % 2147483647
      printf "%s", substr(chars, 1 + s % m, 1)
    }
    printf "\n"
  }'
}

# `nested_ifs N`: a plan whose body nests N if/else blocks.
nested_ifs() {
  awk -v n="$1" 'BEGIN {
    print "+!g : x <-"
    for (i = 0; i < n; i++) printf "%*sif (x) {\n", i, ""
    printf "%*s.print(\"deep\")\n", n, ""
    for (i = n - 1; i >= 0; i--) printf "%*s} else {\n%*s  .print(\"no\")\n%*s}\n", i, "", i, "", i, ""
    print "."
  }'
}

# ---------------------------------------------------------------- running aslc

# `run_limited HARD LIMIT ARGS...`: runs aslc with ARGS, expecting it to
# finish within LIMIT seconds (times ASLC_TIME_SCALE); it is killed after
# HARD seconds, before CTest's timeout, so that the failure says what
# happened. Sets `status`, and leaves the output in stdout.txt and
# stderr.txt.
run_limited() {
  local hard=$1 limit=$2
  shift 2
  run_desc="aslc $(printf '%q ' "$@")"
  run_desc=${run_desc% }
  local start=${EPOCHREALTIME/./}
  timeout -k 2 "$hard" "${prefix[@]}" "$aslc" "$@" >stdout.txt 2>stderr.txt
  status=$?
  local end=${EPOCHREALTIME/./}
  elapsed_ms=$(((end - start) / 1000))
  if ((status == 124 || status == 137)) && ((elapsed_ms >= hard * 1000)); then
    fail "did not finish within ${hard} s (killed)"
  elif ((status >= 128)); then
    fail "killed by signal $((status - 128)) (exit status $status)"
    tail -n 5 stderr.txt >&2
  fi
  # Sanitizer builds report a crash with exit status 1.
  if grep -q -m 1 'ERROR: AddressSanitizer\|ERROR: LeakSanitizer\|runtime error: ' stderr.txt; then
    fail "sanitizer report:"
    grep -m 3 'ERROR: AddressSanitizer\|ERROR: LeakSanitizer\|runtime error: ' stderr.txt | cut -c 1-300 >&2
  fi
  local allowed=$((limit * scale * 1000))
  if ((elapsed_ms > allowed)); then
    fail "took ${elapsed_ms} ms; the limit is $((limit * scale)) s"
  fi
}

# `run LIMIT ARGS...`: the same, killed after 50 s (or the scaled LIMIT, if longer).
run() {
  local limit=$1
  shift
  run_limited $((50 < limit * scale ? limit * scale : 50)) "$limit" "$@"
}

# `json ARGS...` and `text ARGS...`: `aslc check` with JSON or text
# diagnostics, expected to finish within 10 s.
json() { run 10 check --diagnostics-format=json "$@"; }
text() { run 10 check "$@"; }

# ---------------------------------------------------------------- checks

expect_exit() {
  if ((status != $1)); then
    fail "exit status $status, expected $1"
    head -c 2000 stderr.txt >&2
  fi
}

# The JSON output holds a diagnostic with this code.
expect_code() {
  if ! grep -q "\"code\":\"$1\"" stderr.txt; then
    fail "no diagnostic with code '$1'; stderr was:"
    head -c 2000 stderr.txt >&2
  fi
}

expect_no_code() {
  if grep -q "\"code\":\"$1\"" stderr.txt; then
    fail "unexpected diagnostic with code '$1'"
  fi
}

# `expect_count N PATTERN`: exactly N lines of stderr contain PATTERN.
expect_count() {
  local n
  n=$(grep -c -- "$2" stderr.txt)
  if ((n != $1)); then
    fail "$n stderr lines contain '$2', expected $1"
  fi
}

# `expect_at CODE LINE COLUMN`: a diagnostic with CODE at LINE:COLUMN.
expect_at() {
  if ! grep "\"code\":\"$1\"" stderr.txt | grep "\"line\":$2,\"column\":$3," >/dev/null; then
    fail "no '$1' diagnostic at line $2, column $3; stderr was:"
    head -c 2000 stderr.txt >&2
  fi
}

# No errors (warnings are the analyses' business, not this test's).
expect_no_errors() {
  if grep -q '"severity":"\(error\|fatal error\)"' stderr.txt; then
    fail "expected no errors; stderr was:"
    head -c 2000 stderr.txt >&2
  fi
}

expect_no_diagnostics() {
  if [[ -s stderr.txt ]]; then
    fail "expected no diagnostics; stderr was:"
    head -c 2000 stderr.txt >&2
  fi
}

# Every stderr line is one JSON object (checked by jq when it is installed).
expect_json_lines() {
  local bad
  bad=$(grep -c -v '^{"file":.*}$' stderr.txt)
  if ((bad != 0)); then
    fail "$bad stderr lines are not JSON diagnostics"
    grep -v -m 3 '^{"file":.*}$' stderr.txt | cut -c 1-300 >&2
  elif command -v jq >/dev/null && ! jq -e . stderr.txt >/dev/null 2>&1; then
    fail "stderr is not valid JSON lines"
  fi
}

# No stderr line is longer than N bytes: long source lines are shown as a
# window around the caret.
expect_short_lines() {
  local longest
  longest=$(awk '{ if (length($0) > m) m = length($0) } END { print m + 0 }' stderr.txt)
  if ((longest > $1)); then
    fail "a stderr line is $longest bytes long, more than $1"
    awk -v max="$1" 'length($0) > max { print substr($0, 1, 300) "..."; exit }' stderr.txt >&2
  fi
}

# A text-format run printed at least one error with its location.
expect_text_error() {
  if ! grep -q ': error: ' stderr.txt; then
    fail "no 'error:' line in the text output; stderr was:"
    head -c 2000 stderr.txt >&2
  fi
}

# ---------------------------------------------------------------- the cases

case $case_name in
  empty-file)
    # An empty agent is valid.
    : >empty.asl
    json empty.asl
    expect_exit 0
    expect_no_diagnostics
    text -q empty.asl
    expect_exit 0
    expect_no_diagnostics
    ;;

  binary-junk)
    # 4 KiB of every byte value, NULs included: one error is enough.
    bytes 4096 12345 0 255 >junk.asl
    if [[ $(tr -d '\000' <junk.asl | wc -c) == 4096 ]]; then fail "generator: the junk holds no NUL byte"; fi
    json junk.asl
    expect_exit 1
    expect_code nul-byte
    expect_count 1 '"code"'
    expect_json_lines
    text junk.asl
    expect_exit 1
    expect_text_error
    expect_short_lines 400
    ;;

  binary-junk-no-nul)
    # Bytes 1-255: invalid UTF-8, reported a few times and no more.
    bytes 4096 777 1 255 >junk.asl
    json junk.asl
    expect_exit 1
    expect_code invalid-utf8
    if (($(grep -c '"code"' stderr.txt) > 5)); then fail "more than 5 diagnostics for one binary file"; fi
    expect_json_lines
    text junk.asl
    expect_exit 1
    expect_text_error
    expect_short_lines 400
    ;;

  ascii-junk)
    # 64 KiB of printable ASCII: syntax errors up to the error limit.
    printable 65536 42 >junk.asl
    json junk.asl
    expect_exit 1
    expect_code too-many-errors
    expect_count 20 '"severity":"error"'
    expect_json_lines
    text junk.asl
    expect_exit 1
    expect_text_error
    expect_short_lines 400
    ;;

  interface-junk)
    # Bad input through --interface is handled like bad agents.
    bytes 4096 12345 0 255 >junk.asi
    printable 8192 7 >junk2.asi
    printf '+!g <- true.\n' >agent.asl
    json --interface junk.asi agent.asl
    expect_exit 1
    expect_code nul-byte
    json --interface junk2.asi agent.asl
    expect_exit 1
    expect_json_lines
    ;;

  long-string-line)
    # A valid plan on one 1 MiB line: one formula with a 1 MiB string.
    { printf '!g.\n+!g <- .print("'; repeat 1048576 a; printf '").\n'; } >long.asl
    json long.asl
    expect_exit 0
    expect_no_errors
    ;;

  long-list-line)
    # A 1 MiB line: a list of 1000 strings (the longest list the parser
    # allows) of 1 KiB each. It parses; the compiled profile builds terms of
    # at most 32 cells, so the analysis reports exactly one error, at the list.
    item="\"$(repeat 1024 b)\""
    { printf '!g.\n+!g <- X = [%s' "$item"; repeat 999 ",$item"; printf ']; .print(X).\n'; } >long.asl
    json long.asl
    expect_exit 1
    expect_count 1 '"severity":"error"'
    expect_at unbounded-term 2 12
    ;;

  long-line-many-plans)
    # A valid 1 MiB line holding 32,000 plans, each posting the next goal.
    awk 'BEGIN {
      print "!g0."
      for (i = 0; i < 32000; i++) printf "+!g%d <- .print(\"x\"); !g%d. ", i, i + 1
      printf "+!g32000.\n"
    }' >long.asl
    json long.asl
    expect_exit 0
    expect_no_errors
    ;;

  long-garbage-line)
    # 1 MiB of garbage on one line: errors, each shown as a short window of
    # the line around the caret.
    garbage_line 1048576 1 >garbage.asl
    text garbage.asl
    expect_exit 1
    expect_text_error
    expect_short_lines 400
    json garbage.asl
    expect_exit 1
    expect_code expected-syntax
    expect_json_lines
    # An error 900 KB into the line.
    { repeat 300000 'a. '; repeat 1000 'x y z w'; printf '\n'; } >late.asl
    text late.asl
    expect_exit 1
    expect_text_error
    expect_short_lines 400
    json late.asl
    expect_exit 1
    expect_at expected-syntax 1 900003
    ;;

  long-number)
    # A 1 MiB integer: out of range, and the message must not repeat it.
    { printf 'a('; repeat 1048576 9; printf ').\n'; } >number.asl
    json number.asl
    expect_exit 1
    expect_code number-out-of-range
    text number.asl
    expect_exit 1
    expect_text_error
    expect_short_lines 400
    ;;

  long-internal-action-name)
    # An unknown internal action with a 1 MiB name: the "did you mean"
    # search must not take time proportional to the name times the
    # candidates.
    { printf '+!g <- .'; repeat 1048576 a; printf '.\n'; } >name.asl
    json name.asl
    expect_exit 1
    expect_code unknown-internal-action
    ;;

  nested-parens)
    # 10,000 balanced parentheses; the next item is still checked.
    { printf '+!g <- X = '; repeat 10000 '('; printf 1; repeat 10000 ')'; printf '.\n+!h <- ) .\n'; } >parens.asl
    run 5 check --diagnostics-format=json parens.asl
    expect_exit 1
    expect_code nesting-too-deep
    expect_at unbalanced-bracket 2 8
    text parens.asl
    expect_exit 1
    expect_text_error
    expect_short_lines 400
    # 128 levels are allowed.
    { printf '!g.\n+!g <- X = '; repeat 128 '('; printf 1; repeat 128 ')'; printf '; .print(X).\n'; } >ok.asl
    json ok.asl
    expect_exit 0
    expect_no_errors
    ;;

  unclosed-parens)
    # 10,000 '(' and nothing else, at the top level and in a plan body.
    repeat 10000 '(' >open.asl
    run 5 check --diagnostics-format=json open.asl
    expect_exit 1
    expect_code nesting-too-deep
    { printf '+!g <- X = '; repeat 10000 '('; printf '.\n'; } >open2.asl
    run 5 check --diagnostics-format=json open2.asl
    expect_exit 1
    expect_code nesting-too-deep
    ;;

  operator-chain)
    # X = 1+1+...+1 with 1,000,000 terms (2 MB). The limit is generous:
    # aslc builds the whole parse tree before it measures the chain.
    { printf '+!g <- X = 1'; repeat 999999 '+1'; printf '.\n'; } >chain.asl
    run 30 check --diagnostics-format=json chain.asl
    expect_exit 1
    expect_code expression-too-long
    ;;

  out-of-memory)
    # Running out of memory is an error like any other: exit status 1, and
    # with JSON diagnostics nothing but JSON on stderr. The input (a
    # 1,000,000-term chain) needs more than the 256 MiB of address space
    # aslc gets here. Sanitizers reserve far more address space than that
    # (ASLC_SANITIZED is set by the test registration): skipped.
    if [[ ${ASLC_SANITIZED:-0} == 1 ]]; then
      echo "skipped [$case_name]: a sanitizer build"
      exit 77
    fi
    { printf '+!g <- X = 1'; repeat 999999 '+1'; printf '.\n'; } >chain.asl
    # shellcheck disable=SC2016  # expanded by the inner shell
    prefix=(bash -c 'ulimit -v 262144 && exec "$0" "$@"')
    json chain.asl
    prefix=()
    expect_exit 1
    expect_json_lines
    expect_code out-of-memory
    ;;

  operator-chain-limit)
    # 1000 operands are allowed, 1001 are not.
    { printf '!g.\n+!g <- X = 1'; repeat 999 '+1'; printf '; .print(X).\n'; } >ok.asl
    json ok.asl
    expect_exit 0
    expect_no_errors
    { printf '+!g <- X = 1'; repeat 1000 '+1'; printf '.\n'; } >long.asl
    json long.asl
    expect_exit 1
    expect_code expression-too-long
    ;;

  deep-unary-minus)
    # X = - - - ... 1: nesting without brackets must be limited too.
    { printf '+!g <- X = '; repeat 100000 '- '; printf '1.\n'; } >minus.asl
    json minus.asl
    expect_exit 1
    expect_code nesting-too-deep
    ;;

  deep-not)
    # not not not ... x in a context.
    { printf '+!g : '; repeat 100000 'not '; printf 'x <- true.\n'; } >not.asl
    json not.asl
    expect_exit 1
    expect_code nesting-too-deep
    ;;

  deep-power)
    # 2 ** 2 ** ... (right-associative, so nested).
    { printf '+!g <- X = 2'; repeat 100000 ' ** 2'; printf '.\n'; } >power.asl
    json power.asl
    expect_exit 1
    expect_code nesting-too-deep
    ;;

  invalid-utf8)
    # A stray 0xFF inside a string on line 3, column 18 (byte column).
    printf 'a.\n// comment\n+!g <- .print("ab\xffc").\n' >utf8.asl
    json utf8.asl
    expect_exit 1
    expect_code invalid-utf8
    expect_at invalid-utf8 3 18
    grep -q '"message":"invalid UTF-8 byte 0xFF' stderr.txt || fail "the message does not name the byte 0xFF"
    expect_json_lines
    text utf8.asl
    expect_exit 1
    expect_text_error
    grep -q '<FF>' stderr.txt || fail "the source line does not show the byte as <FF>"
    # A sequence cut short by the end of the file.
    printf 'a("\xe2\x82' >cut.asl
    json cut.asl
    expect_exit 1
    expect_at invalid-utf8 1 4
    # Overlong encodings, surrogates and code points past U+10FFFF are
    # invalid too (one file each: a file gets 5 reports at most).
    for bad in '\xc0\x80' '\xe0\x80\x80' '\xed\xa0\x80' '\xf4\x90\x80\x80' '\xf5\x80\x80\x80'; do
      printf 'a.\nb("%b").\n' "$bad" >bad.asl
      json bad.asl
      expect_exit 1
      expect_at invalid-utf8 2 4
    done
    # Valid UTF-8 (2, 3 and 4 bytes) in strings is fine.
    printf 'a("\xe2\x82\xac \xf0\x9f\x98\x80 \xc3\xa9").\n' >valid.asl
    json valid.asl
    expect_exit 0
    expect_no_errors
    ;;

  invalid-utf8-flood)
    # 1 MiB of 0xFF: a few reports, then the file is given up on.
    head -c 1048576 /dev/zero | tr '\000' '\377' >flood.asl
    json flood.asl
    expect_exit 1
    expect_code invalid-utf8
    if (($(grep -c '"code"' stderr.txt) > 5)); then fail "more than 5 diagnostics for one binary file"; fi
    ;;

  nul-byte)
    # A NUL on line 2, column 3.
    printf 'a.\nbc\000d.\n' >nul.asl
    json nul.asl
    expect_exit 1
    expect_code nul-byte
    expect_at nul-byte 2 3
    expect_json_lines
    text nul.asl
    expect_exit 1
    expect_text_error
    ;;

  missing-file)
    json does-not-exist.asl
    expect_exit 1
    expect_code file-not-found
    expect_count 1 '"file":null'
    text does-not-exist.asl
    expect_exit 1
    expect_text_error
    ;;

  directory)
    mkdir folder.asl
    json folder.asl
    expect_exit 1
    expect_code file-is-directory
    ;;

  file-too-large)
    # 16 MiB + 1 byte, sparse: refused without being read.
    truncate -s $((16 * 1024 * 1024 + 1)) big.asl
    run 5 check --diagnostics-format=json big.asl
    expect_exit 1
    expect_code file-too-large
    expect_no_code nul-byte
    # Exactly 16 MiB is allowed (and is NULs).
    truncate -s $((16 * 1024 * 1024)) limit.asl
    json limit.asl
    expect_exit 1
    expect_no_code file-too-large
    expect_code nul-byte
    ;;

  endless-file)
    # A file that never ends (a character device) must be cut off at the
    # size limit, not read until memory runs out.
    run_limited 15 10 check --diagnostics-format=json /dev/zero
    expect_exit 1
    expect_code file-too-large
    ;;

  many-syntax-errors)
    # 100,000 lines, each a syntax error: the error limit stops at 20.
    awk 'BEGIN { for (i = 0; i < 100000; i++) printf "+!g%d <- ) .\n", i }' >errors.asl
    run 5 check --diagnostics-format=json errors.asl
    expect_exit 1
    expect_code too-many-errors
    expect_count 20 '"severity":"error"'
    expect_count 1 '"severity":"fatal error"'
    expect_at unbalanced-bracket 20 10
    expect_json_lines
    run 5 check --diagnostics-format=json --error-limit=5 errors.asl
    expect_exit 1
    expect_code too-many-errors
    expect_count 5 '"severity":"error"'
    run 5 check errors.asl
    expect_exit 1
    expect_text_error
    expect_count 20 ': error: '
    ;;

  many-unhandled-goals)
    # 16,000 plans, each posting a goal that no plan handles: 16,000
    # warnings (Jason runs such a program), and the "did you mean" search
    # must not compare every goal with every plan. The goals form a cycle,
    # the one error.
    awk 'BEGIN {
      print "!g0."
      for (i = 0; i < 16000; i++) printf "+!g%d <- !h%d; !g%d.\n", i, i, (i + 1) % 16000
    }' >goals.asl
    json goals.asl
    expect_exit 1
    expect_code no-relevant-plan
    expect_count 16000 '"code":"no-relevant-plan"'
    expect_count 1 '"severity":"error"'
    expect_code unbounded-stack
    ;;

  many-unknown-beliefs)
    # 16,000 percepts declared, and 16,000 contexts reading beliefs that are
    # neither percepts nor ever added (each one a typo away from a percept).
    awk 'BEGIN { for (i = 0; i < 16000; i++) printf "percept p%d(int).\n", i }' >percepts.asi
    awk 'BEGIN {
      print "!g0."
      for (i = 0; i < 16000; i++) printf "+!g%d : q%d(X) <- .print(X); !g%d.\n", i, i, (i + 1) % 16000
    }' >contexts.asl
    json --interface percepts.asi contexts.asl
    expect_exit 1
    expect_code undeclared-percept
    expect_code too-many-errors
    expect_count 20 '"severity":"error"'
    ;;

  nested-if)
    # 200 nested if/else blocks: over the nesting limit, reported, and the
    # next plan is still checked.
    { nested_ifs 200; printf '+!h <- ) .\n'; } >deep.asl
    run 5 check --diagnostics-format=json deep.asl
    expect_exit 1
    expect_code nesting-too-deep
    expect_code unbalanced-bracket
    text deep.asl
    expect_exit 1
    expect_text_error
    expect_short_lines 400
    # 100 levels are fine.
    { printf 'x.\n!g.\n'; nested_ifs 100; } >ok.asl
    json ok.asl
    expect_exit 0
    expect_no_errors
    ;;

  eof-in-string)
    printf '+!g <- .print("hello' >string.asl
    json string.asl
    expect_exit 1
    expect_code unterminated-string
    expect_at unterminated-string 1 15
    text string.asl
    expect_exit 1
    expect_text_error
    # Ending in a backslash, just after the opening quote.
    printf '+!g <- .print("hello%s' "\\" >string2.asl
    json string2.asl
    expect_exit 1
    expect_code unterminated-string
    printf 'a("' >string3.asl
    json string3.asl
    expect_exit 1
    expect_code unterminated-string
    ;;

  eof-in-quoted-atom)
    printf "a('quoted" >atom.asl
    json atom.asl
    expect_exit 1
    expect_code unterminated-quoted-atom
    ;;

  only-comment-open)
    printf '/*' >comment.asl
    json comment.asl
    expect_exit 1
    expect_code unterminated-comment
    expect_at unterminated-comment 1 1
    text comment.asl
    expect_exit 1
    expect_text_error
    printf 'a.\n/**\n' >comment2.asl
    json comment2.asl
    expect_exit 1
    expect_at unterminated-comment 2 1
    ;;

  usage-no-file)
    run 10 check
    expect_exit 2
    grep -q 'no agent file given' stderr.txt || fail "stderr does not say that no file was given"
    ;;

  usage-bogus-option)
    printf 'a.\n' >x.asl
    run 10 check --bogus x.asl
    expect_exit 2
    grep -q -- '--bogus' stderr.txt || fail "stderr does not name the unknown option"
    ;;

  compile-unwritable-output)
    # An output that cannot be written is an error; nothing is left behind.
    printf '!g.\n+!g <- .print(hi).\n' >x.asl
    run 30 compile --diagnostics-format=json --target host -o missing-dir/x.o x.asl
    expect_exit 1
    expect_json_lines
    expect_code cannot-write
    [[ ! -e missing-dir ]] || fail "an output folder was created"
    ;;

  compile-bad-input-writes-nothing)
    # An agent with errors produces no object: an old file of that name is
    # neither truncated nor overwritten.
    printf '!g.\n+!g <- .print(X).\n' >x.asl
    printf 'old' >x.o
    run 30 compile --diagnostics-format=json --target host -o x.o x.asl
    expect_exit 1
    expect_code unbound-variable
    [[ $(cat x.o) == old ]] || fail "the old output was changed"
    ;;

  run-rp2040-environment-link)
    # On rp2040 a host environment's calls carry int and float words only:
    # an action with a string argument cannot cross, and the run stops
    # before anything is built.
    printf 'action say(string).\n' >say.asi
    printf '!g.\n+!g <- say("hi").\n' >say.asl
    printf 'S--G\n' >m.txt
    run 60 run --diagnostics-format=json --interface say.asi --env maze --maze m.txt --target rp2040 say.asl
    expect_exit 5
    expect_json_lines
    expect_code codegen-failed
    expect_count 1 "only int and float values travel between the emulator and a host environment"
    ;;

  # ---- maze files (aslc run --env maze): the first problem, where it is
  maze-*)
    printf '!go.\n+!go <- follow_segment.\n' >agent.asl
    maze() { run 60 run --diagnostics-format=json --board pololu-3pi-2040 --env maze --maze m.txt "$@" agent.asl; }
    case $case_name in
      maze-dangling-segment)
        printf 'S--+\n   |\n+--G-\n' >m.txt
        maze; expect_exit 1; expect_code maze-syntax; expect_at maze-syntax 3 5; expect_count 1 'at its right end' ;;
      maze-dangling-vertical)
        printf 'S--+--G\n   |\n' >m.txt
        maze; expect_exit 1; expect_at maze-syntax 2 4; expect_count 1 'below it' ;;
      maze-unknown-character)
        printf 'S--+\n   x\n   G\n' >m.txt
        maze; expect_exit 1; expect_at maze-syntax 2 4; expect_count 1 "'x' is not a maze character" ;;
      maze-tab)
        printf 'S--+\n\t  |\n   G\n' >m.txt
        maze; expect_exit 1; expect_at maze-syntax 2 1; expect_count 1 'a tab is not a maze character' ;;
      maze-no-start)
        printf '+--G\n' >m.txt
        maze; expect_exit 1; expect_at maze-syntax 1 1; expect_count 1 "no start 'S'" ;;
      maze-no-goal)
        printf 'S--+\n' >m.txt
        maze; expect_exit 1; expect_at maze-syntax 1 1; expect_count 1 "no goal 'G'" ;;
      maze-empty)
        : >m.txt
        maze; expect_exit 1; expect_at maze-syntax 1 1; expect_count 1 "no start 'S'" ;;
      maze-two-goals)
        printf 'S--G--G\n' >m.txt
        maze; expect_exit 1; expect_at maze-syntax 1 7; expect_count 1 "a second goal 'G'; the first is at line 1, column 4" ;;
      maze-start-two-segments)
        printf 'G--S--+\n' >m.txt
        maze; expect_exit 1; expect_at maze-syntax 1 4; expect_count 1 "exactly one segment; it has 2" ;;
      maze-lonely-node)
        printf 'S--G\n\n+\n' >m.txt
        maze; expect_exit 1; expect_at maze-syntax 3 1; expect_count 1 'on no segment' ;;
      maze-nul-byte)
        printf 'S--G\0\n' >m.txt
        maze; expect_exit 1; expect_at maze-syntax 1 5; expect_count 1 'byte 0x00 is not a maze character' ;;
      maze-missing-file)
        maze; expect_exit 1; expect_code file-not-found ;;
      maze-crlf-line-ends)
        # Line ends do not count as characters: S east to a corner, south to G.
        printf 'S--+\r\n   |\r\n   G\r\n' >m.txt
        printf '!go.\n+!go <- follow_segment; check_situation; turn_right; follow_segment; stop.\n' >agent.asl
        maze; expect_exit 0; expect_no_errors ;;
      maze-needs-a-maze)
        run 10 run --board pololu-3pi-2040 --env maze agent.asl; expect_exit 2; expect_count 1 'needs a maze file' ;;
      maze-options-need-env-maze)
        printf 'S--G\n' >m.txt
        run 10 run --board pololu-3pi-2040 --env stub --maze m.txt agent.asl; expect_exit 2
        expect_count 1 'is an option of --env maze' ;;
      *) echo "bad-input.sh: unknown case '$case_name'" >&2; exit 2 ;;
    esac
    ;;

  *)
    echo "bad-input.sh: unknown case '$case_name'" >&2
    exit 2
    ;;
esac

if ((failures)); then
  echo "FAIL [$case_name]: $failures check(s) failed" >&2
  exit 1
fi
echo "ok [$case_name]"
