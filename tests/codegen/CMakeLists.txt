# Tests of the objects `aslc compile` writes and of `aslc run` (ctest -L
# codegen). Each script's header says what it checks; all of them are run as
#   bash SCRIPT.sh ASLC SOURCE_DIR
# with the tools below in the environment. A missing tool makes the test
# fail with a message, never pass (scripts/setup.sh installs them all).
find_program(ASLC_READELF NAMES readelf arm-none-eabi-readelf llvm-readelf-19 llvm-readelf)
find_program(ASLC_ARM_OBJDUMP arm-none-eabi-objdump)
find_program(ASLC_ARM_AS arm-none-eabi-as)
find_program(ASLC_LLVM_AS NAMES llvm-as-19 llvm-as)
find_program(ASLC_CC NAMES cc gcc clang)
find_program(ASLC_CODEGEN_NODE node)

set(codegen_tools
  "READELF=$<IF:$<BOOL:${ASLC_READELF}>,${ASLC_READELF},readelf>"
  "ARM_OBJDUMP=$<IF:$<BOOL:${ASLC_ARM_OBJDUMP}>,${ASLC_ARM_OBJDUMP},arm-none-eabi-objdump>"
  "ARM_AS=$<IF:$<BOOL:${ASLC_ARM_AS}>,${ASLC_ARM_AS},arm-none-eabi-as>"
  "LLVM_AS=$<IF:$<BOOL:${ASLC_LLVM_AS}>,${ASLC_LLVM_AS},llvm-as-19>"
  "CC=$<IF:$<BOOL:${ASLC_CC}>,${ASLC_CC},cc>"
  "NODE=$<IF:$<BOOL:${ASLC_CODEGEN_NODE}>,${ASLC_CODEGEN_NODE},node>")

set(codegen_tests
  ram-matches-analysis  # .data + .bss == ram_bytes; only storage objects in them
  thumb1-only           # rp2040: Thumb-1 instructions, v6S-M attributes, allowed imports
  doubles-only-with-power  # rp2040: double routines only where the program has **
  host-object           # host: x86-64 relocatable, exports exactly P_init/P_step/P_stats
  header                # --emit=header: strict C11, the board's prototypes
  two-agents            # two agents in one program, stepped in turns
  emit-kinds            # --emit asm/llvm, -O0..-Os
  run-exit-codes        # aslc run: exit statuses, stdout and stderr
  out-parameters)       # out parameters of actions and internal actions, in C, on both targets
# Under the sanitizers aslc runs several times slower. ram-matches-analysis
# (every conformance program compiled twice) checks sizes, not memory
# safety, and its compiles are the conformance suite's, which runs
# sanitized: released build only.
set(codegen_timeout 300)  # ram-matches-analysis compiles every conformance program twice
if(ASLC_SANITIZE)
  set(codegen_timeout 900)
  list(REMOVE_ITEM codegen_tests ram-matches-analysis)
endif()
foreach(name ${codegen_tests})
  add_test(NAME codegen.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh $<TARGET_FILE:aslc> ${PROJECT_SOURCE_DIR})
  set_tests_properties(codegen.${name} PROPERTIES
    LABELS codegen
    TIMEOUT ${codegen_timeout}
    ENVIRONMENT "${codegen_tools}")
endforeach()
