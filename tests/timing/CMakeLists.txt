# The latency analysis (timing/): cycle tables, coverage, errors (GoogleTest,
# timing.*), and soundness on the maze agent (observed <= bound in rp2040js).
find_program(ASLC_TIMING_ARM_GCC arm-none-eabi-gcc)
find_program(ASLC_TIMING_NODE node)
# driver/Latency.cpp (the capacities the marks name) and Json.cpp are
# compiled in: the driver is an executable, not a library.
add_executable(aslc_timing_tests TimingTest.cpp ${PROJECT_SOURCE_DIR}/driver/Latency.cpp ${PROJECT_SOURCE_DIR}/driver/Json.cpp)
target_link_libraries(aslc_timing_tests PRIVATE aslc_timing aslc_pipeline GTest::gtest_main)
target_compile_definitions(aslc_timing_tests PRIVATE ASLC_TEST_ROOT="${PROJECT_SOURCE_DIR}"
                           ASLC_ARM_GCC="${ASLC_TIMING_ARM_GCC}" ASLC_NODE="${ASLC_TIMING_NODE}")
aslc_warnings(aslc_timing_tests)
gtest_discover_tests(aslc_timing_tests TEST_PREFIX timing. DISCOVERY_MODE PRE_TEST PROPERTIES LABELS timing TIMEOUT 300)

# The bounds leg checks soundness on every program of tests/bounds (each
# conformance case checks its own, tests/conformance/run-case.sh); under the
# sanitizers the maze leg runs the same analysis code.
set(timing_suites maze)
if(NOT ASLC_SANITIZE)
  list(APPEND timing_suites bounds)
endif()
foreach(suite ${timing_suites})
  add_test(NAME timing.soundness.${suite}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/soundness.sh $<TARGET_FILE:aslc> ${PROJECT_SOURCE_DIR} ${suite})
  set_tests_properties(timing.soundness.${suite} PROPERTIES LABELS "timing;emulator" TIMEOUT 900)
endforeach()

add_test(NAME timing.cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli.sh $<TARGET_FILE:aslc> ${PROJECT_SOURCE_DIR})
set_tests_properties(timing.cli PROPERTIES LABELS timing TIMEOUT 120)
