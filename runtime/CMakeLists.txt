# The agent runtime: freestanding C11 that runs on the host and on boards.

add_library(aslc_runtime_format STATIC src/format.c)
set_target_properties(aslc_runtime_format PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(aslc_runtime_format PRIVATE -Wall -Wextra -Wpedantic)

# The whole runtime built for the host, for the unit tests (tests/unit/RuntimeTest.cpp),
# which provide the hooks and the agent's compiled parts themselves.
add_library(aslc_runtime_host STATIC src/cycle.c src/beliefs.c src/annotations.c src/terms.c src/math.c src/solver.c src/format.c src/table.c src/library.c src/clock.c)
set_target_properties(aslc_runtime_host PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_include_directories(aslc_runtime_host PUBLIC include PRIVATE src)
target_compile_options(aslc_runtime_host PRIVATE -Wall -Wextra)
