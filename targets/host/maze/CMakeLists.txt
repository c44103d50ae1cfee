# The maze simulation's C sources are compiled by `aslc run --env maze` at
# run time, with the agent. aslc itself links the maze parser, to check a
# maze file before it builds anything.
add_library(aslc_maze_format STATIC maze.c)
set_target_properties(aslc_maze_format PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_include_directories(aslc_maze_format PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(aslc_maze_format PRIVATE -Wall -Wextra -Wpedantic -Wshadow)

# The whole simulation, with warnings as for aslc's own code (aslc compiles
# it with -w when it runs an agent).
add_library(aslc_maze_simulation OBJECT maze.c robot.c report.c board.c)
set_target_properties(aslc_maze_simulation PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_include_directories(aslc_maze_simulation PRIVATE ${PROJECT_SOURCE_DIR}/targets/harness)
target_compile_options(aslc_maze_simulation PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
