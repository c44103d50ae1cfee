# Golden tests. Diagnostics tests hold their expectations inside the .asl
# file (`// expected-error {{...}}`, checked by `aslc check --verify`); a
# first-line `// ARGS: ...` adds command-line arguments (paths relative to
# the test's folder). AST tests compare `aslc parse --dump-ast` with the
# .ast file beside them; scripts/update-golden.sh rewrites those.
file(GLOB diagnostic_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/diagnostics/*.asl)
foreach(test ${diagnostic_tests})
  get_filename_component(name ${test} NAME_WE)
  file(STRINGS ${test} first_line LIMIT_COUNT 1)
  set(extra_args "")
  if(first_line MATCHES "^// ARGS: (.*)$")
    separate_arguments(extra_args UNIX_COMMAND "${CMAKE_MATCH_1}")
  endif()
  add_test(NAME golden.diagnostics.${name}
           COMMAND aslc check --verify ${extra_args} ${test}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/diagnostics)
endforeach()

# Includes found through the Jason or JaCaMo project around the agent.
add_test(NAME golden.diagnostics.include-project
         COMMAND aslc check --verify ${CMAKE_CURRENT_SOURCE_DIR}/include-project/src/agt/agent.asl)

# Code generation's diagnostics: `aslc compile --verify`, nothing written
# (a first-line `// ARGS: ...` as above).
file(GLOB codegen_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/codegen/*.asl)
foreach(test ${codegen_tests})
  get_filename_component(name ${test} NAME_WE)
  file(STRINGS ${test} first_line LIMIT_COUNT 1)
  set(extra_args "")
  if(first_line MATCHES "^// ARGS: (.*)$")
    separate_arguments(extra_args UNIX_COMMAND "${CMAKE_MATCH_1}")
  endif()
  add_test(NAME golden.codegen.${name}
           COMMAND aslc compile --verify --target host ${extra_args} ${test}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/codegen)
endforeach()

file(GLOB ast_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ast/*.asl)
foreach(test ${ast_tests})
  get_filename_component(name ${test} NAME_WE)
  get_filename_component(dir ${test} DIRECTORY)
  add_test(NAME golden.ast.${name}
           COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:aslc>|parse|--dump-ast|${name}.asl
                   -DEXPECT_EXIT=0 -DEXPECT_STDOUT=${dir}/${name}.ast -DEXPECT_NO_STDERR=ON
                   -DACTUAL=${CMAKE_CURRENT_BINARY_DIR}/${name}.ast.actual
                   -P ${PROJECT_SOURCE_DIR}/tests/RunTool.cmake
           WORKING_DIRECTORY ${dir})
endforeach()

# Every diagnostic kind in support/DiagnosticKinds.def must be produced by
# some test (released build only: it reruns the golden programs, which the
# sanitized build runs as its own tests).
if(NOT ASLC_SANITIZE)
  add_test(NAME golden.every_diagnostic_kind_is_tested
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/coverage.sh $<TARGET_FILE:aslc> ${PROJECT_SOURCE_DIR})
endif()

# The reference program's syntax tree.
add_test(NAME golden.ast.maze_example
         COMMAND ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:aslc>|parse|--dump-ast|examples/maze/maze.asl
                 -DEXPECT_EXIT=0 -DEXPECT_STDOUT=${CMAKE_CURRENT_SOURCE_DIR}/ast/maze-example.ast
                 -DACTUAL=${CMAKE_CURRENT_BINARY_DIR}/maze-example.ast.actual
                 -DEXPECT_NO_STDERR=ON -P ${PROJECT_SOURCE_DIR}/tests/RunTool.cmake
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
