# Random agents (genagent.py), each compiled and run on the host and in the
# emulated RP2040 by check.py: same lines on both, the lines genagent.py
# computed, and observed maxima within the static bounds. Batches of
# consecutive seeds, so that ctest -j runs them side by side; the long run
# is bench/random/.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
# Sanitized builds compile several times slower: fewer agents there.
set(batches 8)
set(batch_size 12)
if(ASLC_SANITIZE)
  set(batches 3)
  set(batch_size 8)
endif()
# -DASLC_RANDOM_BATCHES=N and -DASLC_RANDOM_BATCH_SIZE=N choose others.
if(DEFINED ASLC_RANDOM_BATCHES)
  set(batches ${ASLC_RANDOM_BATCHES})
endif()
if(DEFINED ASLC_RANDOM_BATCH_SIZE)
  set(batch_size ${ASLC_RANDOM_BATCH_SIZE})
endif()
math(EXPR last "${batches} - 1")
foreach(batch RANGE ${last})
  math(EXPR first "${batch} * ${batch_size} + 1")
  add_test(NAME random.batch.${batch}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check.py $<TARGET_FILE:aslc> ${first} ${batch_size})
  set_tests_properties(random.batch.${batch} PROPERTIES TIMEOUT 900 LABELS random)
endforeach()
# Agents of ten intentions alive, whose interleavings the exploration
# cannot finish: they get coarse bounds, which must hold too (released build
# only: under the sanitizers each takes minutes).
if(NOT ASLC_SANITIZE)
  add_test(NAME random.ten-intentions
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check.py $<TARGET_FILE:aslc> 1001 4 --intentions 10)
  set_tests_properties(random.ten-intentions PROPERTIES TIMEOUT 900 LABELS random)
endif()
