# Bad-input robustness tests: aslc must never crash, hang or abort, whatever
# it is given. bad-input.sh generates each input and checks the exit status,
# the diagnostic codes and the time taken; every case is its own test.
#   ctest -L robustness
set(robustness_cases
  empty-file
  binary-junk
  binary-junk-no-nul
  ascii-junk
  interface-junk
  long-string-line
  long-list-line
  long-line-many-plans
  long-garbage-line
  long-number
  long-internal-action-name
  nested-parens
  unclosed-parens
  operator-chain
  operator-chain-limit
  out-of-memory
  deep-unary-minus
  deep-not
  deep-power
  invalid-utf8
  invalid-utf8-flood
  nul-byte
  missing-file
  directory
  file-too-large
  endless-file
  many-syntax-errors
  many-unhandled-goals
  many-unknown-beliefs
  nested-if
  eof-in-string
  eof-in-quoted-atom
  only-comment-open
  usage-no-file
  usage-bogus-option
  compile-unwritable-output
  compile-bad-input-writes-nothing
  run-rp2040-environment-link
  maze-dangling-segment
  maze-dangling-vertical
  maze-unknown-character
  maze-tab
  maze-no-start
  maze-no-goal
  maze-empty
  maze-two-goals
  maze-start-two-segments
  maze-lonely-node
  maze-nul-byte
  maze-missing-file
  maze-crlf-line-ends
  maze-needs-a-maze
  maze-options-need-env-maze)

# Sanitized builds run several times slower (scripts/test.sh also scales the
# script's own limits with ASLC_TIME_SCALE).
set(robustness_timeout 60)
set(robustness_sanitized 0)
if(ASLC_SANITIZE)
  set(robustness_timeout 300)
  set(robustness_sanitized 1)
endif()
foreach(case ${robustness_cases})
  add_test(NAME robustness.${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad-input.sh $<TARGET_FILE:aslc> ${case})
  # Exit status 77: the case does not apply to this build (see bad-input.sh).
  set_tests_properties(robustness.${case} PROPERTIES TIMEOUT ${robustness_timeout} LABELS robustness
                       SKIP_RETURN_CODE 77 ENVIRONMENT ASLC_SANITIZED=${robustness_sanitized})
endforeach()

# The files aslc writes and the runs it starts (outputs.sh): bad output paths
# (folders, devices, missing folders, standard output), old outputs kept on
# failure, TMPDIR, and the run limits on both targets.
set(output_cases
  compile-output-directory
  compile-output-device
  compile-dev-full
  compile-output-fifo
  compile-output-stdout
  compile-unwritable-folder
  compile-keeps-old-output
  compile-interrupted
  run-stats-dev-full
  run-outputs-before-the-run
  run-keeps-old-outputs
  run-tmpdir-missing
  run-tmpdir-file
  run-no-exceptions
  run-limits-host
  run-limits-rp2040
  run-limit-usage)
foreach(case ${output_cases})
  add_test(NAME robustness.${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/outputs.sh $<TARGET_FILE:aslc> ${case})
  set_tests_properties(robustness.${case} PROPERTIES TIMEOUT ${robustness_timeout} LABELS robustness
                       SKIP_RETURN_CODE 77)
endforeach()

# Large valid agents (scale.sh, programs from bench/scale/gen.sh): deep-*
# cases are programs whose length was the depth of a recursion; scale-*
# cases run one command at a size where the quadratic code took more than
# 10 s, with a limit generous enough that only a return to quadratic
# growth fails it. Timing itself is the benchmark's business
# (bench/scale/README.md).
set(scale_cases
  deep-rule-chain
  deep-rule-depth
  deep-goal-chain
  deep-belief-chain
  deep-body
  deep-elif
  deepest-terms
  scale-goal-chain-compile
  scale-elif-compile
  scale-fanout-compile
  scale-initial-goals-compile
  scale-elif-run
  scale-belief-chain-check
  scale-variables-check
  scale-beliefs-analyze
  scale-plans-check
  limit-16-bit-counts)
# The scale-* cases measure growth, which the sanitizers' own slowness
# hides: released build only (the deep-* cases, whose depth the sanitizers'
# larger frames make deeper, run in both).
if(ASLC_SANITIZE)
  list(FILTER scale_cases EXCLUDE REGEX "^scale-")
endif()
foreach(case ${scale_cases})
  add_test(NAME robustness.${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scale.sh $<TARGET_FILE:aslc> ${case})
  set_tests_properties(robustness.${case} PROPERTIES TIMEOUT ${robustness_timeout} LABELS "robustness;scale")
endforeach()
