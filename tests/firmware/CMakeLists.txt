# The Pololu 3pi+ 2040 firmware (aslc firmware, docs/firmware.md):
#   ctest -L firmware
# firmware.images      aslc firmware builds the maze agent as .uf2 and .elf;
#                      its printed sizes equal the ELF's, within the budget
#                      (32 KB flash, 16 KB static RAM), Thumb-1 only
# firmware.boot2-crc   the boot2 checksum, recomputed through zlib
# firmware.uf2         the UF2 blocks decoded and compared with the ELF
# firmware.boot        the ELF boots in rp2040js from boot2: clocks, SSI,
#                      pads, LED, button A, motors, phase pins (and none
#                      with --no-phase-pins)
# firmware.sensors     RC reads on a simulated floor, calibration, line
#                      position, set_motors: the agent's view and the PWM
# firmware.maze-api    follow_segment, check_situation, turn_left on a floor
#                      scripted in time: motor speeds, directions, percepts
# firmware.buttons     buttons B (BOOTSEL, read from RAM) and C as percepts
# firmware.user-library  a user internal action (--interface, --lib) in C:
#                      the motor speeds it computes
# firmware.fault       an agent's run-time fault and a HardFault: motors
#                      stopped, the LED's codes
# firmware.cli-*       the command's usage errors
# Each check is written from the datasheet, the UF2 spec or Pololu's figures,
# in Python, apart from the code under test.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(NODE node)
find_program(LLVM_OBJDUMP NAMES llvm-objdump-19 llvm-objdump)
set(images ${CMAKE_CURRENT_BINARY_DIR}/images)
set(here ${CMAKE_CURRENT_SOURCE_DIR})

function(firmware_test name)
  add_test(NAME firmware.${name} COMMAND ${ARGN})
  set_tests_properties(firmware.${name} PROPERTIES LABELS firmware TIMEOUT 120)
endfunction()

firmware_test(images ${Python3_EXECUTABLE} ${here}/build_images.py $<TARGET_FILE:aslc>
              ${PROJECT_SOURCE_DIR}/examples/maze/maze.asl ${LLVM_OBJDUMP} ${images})
set_tests_properties(firmware.images PROPERTIES FIXTURES_SETUP firmware_images)
firmware_test(boot2-crc ${Python3_EXECUTABLE} ${here}/check_boot2.py ${images}/maze.elf)
firmware_test(uf2 ${Python3_EXECUTABLE} ${here}/check_uf2.py ${images}/maze.uf2 ${images}/maze.elf)
firmware_test(boot ${Python3_EXECUTABLE} ${here}/check_boot.py ${NODE}
              ${PROJECT_SOURCE_DIR}/targets/pololu-3pi-2040/emulate.mjs ${images}/maze.elf ${images}/boot.json)
firmware_test(boot-no-phase-pins ${Python3_EXECUTABLE} ${here}/check_boot.py ${NODE}
              ${PROJECT_SOURCE_DIR}/targets/pololu-3pi-2040/emulate.mjs ${images}/maze-no-phase-pins.elf
              ${images}/boot-no-phase-pins.json --no-phase-pins)
firmware_test(sensors ${Python3_EXECUTABLE} ${here}/check_sensors.py $<TARGET_FILE:aslc> ${NODE}
              ${PROJECT_SOURCE_DIR}/targets/pololu-3pi-2040/emulate.mjs ${here}/sensors.asl ${images})
firmware_test(fault ${Python3_EXECUTABLE} ${here}/check_fault.py $<TARGET_FILE:aslc> ${NODE}
              ${PROJECT_SOURCE_DIR}/targets/pololu-3pi-2040/emulate.mjs ${here}/fault.asl ${images})
firmware_test(maze-api ${Python3_EXECUTABLE} ${here}/check_maze_api.py $<TARGET_FILE:aslc> ${NODE}
              ${PROJECT_SOURCE_DIR}/targets/pololu-3pi-2040/emulate.mjs ${here}/maze_api.asl ${images})
firmware_test(buttons ${Python3_EXECUTABLE} ${here}/check_buttons.py $<TARGET_FILE:aslc> ${NODE}
              ${PROJECT_SOURCE_DIR}/targets/pololu-3pi-2040/emulate.mjs ${here}/buttons.asl ${images})
firmware_test(user-library ${Python3_EXECUTABLE} ${here}/check_user_library.py $<TARGET_FILE:aslc> ${NODE}
              ${PROJECT_SOURCE_DIR}/targets/pololu-3pi-2040/emulate.mjs ${here}/user_library.asl ${images})
set_tests_properties(firmware.boot2-crc firmware.uf2 firmware.boot firmware.boot-no-phase-pins
                     PROPERTIES FIXTURES_REQUIRED firmware_images)

# Usage errors: exit 2, a message that says what to do, no image written.
function(firmware_usage_test name match)
  aslc_usage_test(firmware.cli-${name} firmware "${match}" firmware|${ARGN})
endfunction()
set(maze ${PROJECT_SOURCE_DIR}/examples/maze/maze.asl)
firmware_usage_test(suffix "cannot tell the kind of image from the name 'maze.bin'; name it OUT.uf2 or OUT.elf"
                    ${maze}|--board|pololu-3pi-2040|-o|maze.bin)
firmware_usage_test(no-board "no board given" ${maze}|-o|maze.uf2)
firmware_usage_test(unknown-board "unknown board 'pololu-3pi'" ${maze}|--board|pololu-3pi|-o|maze.uf2)
firmware_usage_test(no-output "no output file given" ${maze}|--board|pololu-3pi-2040)
# A build tool that is not there: exit 5, saying which.
aslc_missing_tool_test(firmware.cli-missing-tool firmware ${CMAKE_CURRENT_BINARY_DIR}/no-tools
                       "cannot run 'clang-19' to build the firmware"
                       firmware|${maze}|--board|pololu-3pi-2040|-o|missing.uf2|-w)
