# Conformance suite for `aslc run`: one feature per program, the expected
# stdout derived in each program's header from Jason's documented behaviour
# (and, for the standard library's cases, recorded from Jason; see
# run-case.sh for what is checked). Every case runs on both targets:
# conformance.host.NAME and conformance.rp2040.NAME (the rp2040 runs need
# node); and once more as a large agent, whose steps code generation keeps
# in tables: conformance.host-tables.NAME and conformance.rp2040-tables.NAME
# (but for the standard library's cases; rp2040-tables for the first 40,
# host-tables for the others, below; a sanitized build runs the host
# variant only).
# Features code generation does not compile yet (each is a clear error from
# `aslc compile`, never a silent change): their cases are skipped, not
# dropped, and run again as soon as the tag leaves this list (none today).
set(ASLC_CONFORMANCE_UNSUPPORTED "" CACHE STRING
  "Comma-separated feature tags (see the '// features:' lines in tests/conformance) whose conformance cases are skipped")
# The environment variable is one comma-separated list; a CMake list works too.
string(REPLACE ";" "," conformance_unsupported "${ASLC_CONFORMANCE_UNSUPPORTED}")

find_program(ASLC_NODE_EXECUTABLE node)
if(NOT ASLC_NODE_EXECUTABLE)
  message(WARNING "node not found: the conformance.rp2040.* tests will fail (run scripts/setup.sh)")
endif()

# Under the sanitizers the host variant only: what they check is aslc
# itself, and its rp2040 code generation is run there on every conformance
# program by timing.TestAgents (the agents' code runs in the emulator,
# which no sanitizer watches). The table variants would double the slowest
# part of the suite, and the compiler code they add to is exercised by the
# host variant.
set(conformance_variants host)
if(NOT ASLC_SANITIZE)
  list(APPEND conformance_variants rp2040 host-tables rp2040-tables)
endif()

# The table variants skip the standard library's cases (100 to 389): their
# actions are compiled as code in either layout, which the plain variants
# run; the tables' steps and plan selection are the core language's, whose
# cases (below 100, and 390 on) run as tables on one target at least: the
# first 40 on Thumb (rp2040-tables), the others on the host (host-tables).
file(GLOB conformance_cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.asl)
foreach(case ${conformance_cases})
  get_filename_component(name ${case} NAME_WE)
  set(case_variants ${conformance_variants})
  if(name MATCHES "^(1[0-9][0-9]|2[0-9][0-9]|3[0-8][0-9])-")
    list(FILTER case_variants EXCLUDE REGEX "tables$")
  elseif(name MATCHES "^[0-3][0-9]-")
    list(FILTER case_variants EXCLUDE REGEX "^host-tables$")
  else()
    list(FILTER case_variants EXCLUDE REGEX "^rp2040-tables$")
  endif()
  foreach(variant ${case_variants})
    string(REPLACE "-" ";" words ${variant})  # the target, then `tables` or nothing
    list(GET words 0 target)
    set(test conformance.${variant}.${name})
    if(target STREQUAL "rp2040" AND NOT ASLC_NODE_EXECUTABLE)
      add_test(NAME ${test} COMMAND bash -c "echo 'node was not found when the build was configured (scripts/setup.sh installs it)'; exit 1")
    else()
      add_test(NAME ${test}
        COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run-case.sh $<TARGET_FILE:aslc> ${case} ${words})
    endif()
    set_tests_properties(${test} PROPERTIES
      SKIP_RETURN_CODE 77
      LABELS conformance
      TIMEOUT 60
      ENVIRONMENT "ASLC_CONFORMANCE_UNSUPPORTED=${conformance_unsupported}")
  endforeach()
endforeach()
