# The paper's maze agent in the simulated line maze (docs/maze.md):
#   ctest -L maze
# maze.walker.self-test   the reference walker against walks derived by hand
# maze.walk.NAME          the reference walk reaches G on each example maze
# maze.TARGET.NAME        aslc run on each example maze (host and rp2040):
#                         the path and action counts equal the reference
#                         left-hand-rule walk, exit 0, the picture is an SVG
# maze.TARGET.no-line     follow_segment facing no line fails and the agent
#                         sees the failure
# maze.TARGET.low-level-api  percepts with arguments and int-argument actions
#                         (through the emulator's environment link on rp2040)
# The reference walker is a separate, small reading of the maze spec
# (left_hand_walk.cpp), so the simulation is not checked against itself.
add_executable(left_hand_walk left_hand_walk.cpp)
aslc_warnings(left_hand_walk)

set(maze_agent ${PROJECT_SOURCE_DIR}/examples/maze/maze.asl)
set(maze_out ${CMAKE_CURRENT_BINARY_DIR}/out)

function(maze_test name)
  add_test(NAME maze.${name} COMMAND ${ARGN})
  set_tests_properties(maze.${name} PROPERTIES LABELS maze TIMEOUT 120)
endfunction()

maze_test(walker.self-test bash ${CMAKE_CURRENT_SOURCE_DIR}/self-test.sh $<TARGET_FILE:left_hand_walk>)

file(GLOB mazes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/maze/mazes/*.txt)
foreach(maze ${mazes})
  get_filename_component(name ${maze} NAME_WE)
  # Exit status 3: the walk does not reach G (a loop around the goal).
  maze_test(walk.${name} $<TARGET_FILE:left_hand_walk> ${maze})
  foreach(target host rp2040)
    maze_test(${target}.${name} bash ${CMAKE_CURRENT_SOURCE_DIR}/run-maze.sh
      $<TARGET_FILE:aslc> ${maze_agent} ${maze} ${target} ${maze_out}/${target}/${name}
      --walk $<TARGET_FILE:left_hand_walk>)
  endforeach()
endforeach()

foreach(target host rp2040)
  maze_test(${target}.no-line bash ${CMAKE_CURRENT_SOURCE_DIR}/run-maze.sh
    $<TARGET_FILE:aslc> ${CMAKE_CURRENT_SOURCE_DIR}/no-line.asl ${CMAKE_CURRENT_SOURCE_DIR}/dead-end.txt
    ${target} ${maze_out}/${target}/no-line
    --exit 6 --stdout ${CMAKE_CURRENT_SOURCE_DIR}/no-line.out
    --reached false --path "[[0,0],[0,3]]" --picture no)
endforeach()

foreach(target host rp2040)
  maze_test(${target}.low-level-api bash ${CMAKE_CURRENT_SOURCE_DIR}/run-maze.sh
    $<TARGET_FILE:aslc> ${CMAKE_CURRENT_SOURCE_DIR}/low-level.asl ${CMAKE_CURRENT_SOURCE_DIR}/corner.txt
    ${target} ${maze_out}/${target}/low-level-api
    --stdout ${CMAKE_CURRENT_SOURCE_DIR}/low-level.out --reached true --path "[[0,0],[0,3],[2,3]]")
endforeach()
