# Code generation: agent model -> LLVM IR -> objects, with the runtime
# (runtime/src/*.c) compiled to LLVM bitcode for each target and embedded in
# aslc, so every agent object is self-contained.
find_package(LLVM 19.1 REQUIRED CONFIG HINTS /usr/lib/llvm-19/lib/cmake/llvm)
find_program(ASLC_CLANG NAMES clang-19 HINTS ${LLVM_TOOLS_BINARY_DIR} REQUIRED)
find_program(ASLC_LLVM_LINK NAMES llvm-link-19 llvm-link HINTS ${LLVM_TOOLS_BINARY_DIR} REQUIRED)

set(runtime_dir ${PROJECT_SOURCE_DIR}/runtime)
set(runtime_sources ${runtime_dir}/src/cycle.c ${runtime_dir}/src/beliefs.c ${runtime_dir}/src/annotations.c ${runtime_dir}/src/terms.c ${runtime_dir}/src/math.c ${runtime_dir}/src/solver.c
                    ${runtime_dir}/src/format.c ${runtime_dir}/src/library.c ${runtime_dir}/src/clock.c)
file(GLOB runtime_headers ${runtime_dir}/src/*.h ${runtime_dir}/include/aslc/*.h)

# name: rp2040 or host; the flags pick the target's ABI. Two modules each:
# the runtime, and the step tables only large agents link (table.c).
function(aslc_runtime_bitcode name)
  set(embedded_files)
  foreach(module runtime tables)
    set(sources ${runtime_sources})
    set(base runtime-${name})
    if(module STREQUAL "tables")
      set(sources ${runtime_dir}/src/table.c)
      set(base runtime-tables-${name})
    endif()
    set(objects)
    foreach(source ${sources})
      get_filename_component(stem ${source} NAME_WE)
      set(bc ${CMAKE_CURRENT_BINARY_DIR}/runtime-${name}-${stem}.bc)
      add_custom_command(OUTPUT ${bc}
        COMMAND ${ASLC_CLANG} ${ARGN} -std=c11 -Os -ffreestanding -fomit-frame-pointer -Wall -Wextra -Werror
                -I${runtime_dir}/include -I${runtime_dir}/src -emit-llvm -c ${source} -o ${bc}
        DEPENDS ${source} ${runtime_headers} VERBATIM)
      list(APPEND objects ${bc})
    endforeach()
    set(linked ${CMAKE_CURRENT_BINARY_DIR}/${base}.bc)
    add_custom_command(OUTPUT ${linked} COMMAND ${ASLC_LLVM_LINK} ${objects} -o ${linked} DEPENDS ${objects} VERBATIM)
    set(embedded ${CMAKE_CURRENT_BINARY_DIR}/${base}.inc)
    add_custom_command(OUTPUT ${embedded}
      COMMAND ${CMAKE_COMMAND} -DINPUT=${linked} -DOUTPUT=${embedded} -P ${PROJECT_SOURCE_DIR}/cmake/EmbedBytes.cmake
      DEPENDS ${linked} ${PROJECT_SOURCE_DIR}/cmake/EmbedBytes.cmake VERBATIM)
    list(APPEND embedded_files ${embedded})
  endforeach()
  set(runtime_embedded ${runtime_embedded} ${embedded_files} PARENT_SCOPE)
endfunction()

set(runtime_embedded)
# -fshort-enums: the AAPCS variant arm-none-eabi-gcc uses (the object says so).
aslc_runtime_bitcode(rp2040 --target=thumbv6m-none-eabi -mcpu=cortex-m0plus -mfloat-abi=soft -fshort-enums)
aslc_runtime_bitcode(host --target=x86_64-unknown-linux-gnu -fPIC)
set(abi_header ${CMAKE_CURRENT_BINARY_DIR}/agent-h.inc)
add_custom_command(OUTPUT ${abi_header}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${runtime_dir}/include/aslc/agent.h -DOUTPUT=${abi_header}
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedBytes.cmake
  DEPENDS ${runtime_dir}/include/aslc/agent.h ${PROJECT_SOURCE_DIR}/cmake/EmbedBytes.cmake VERBATIM)

aslc_library(aslc_codegen AgentModel.cpp Emitter.cpp Header.cpp TargetMachine.cpp ${runtime_embedded} ${abi_header})
target_include_directories(aslc_codegen PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(aslc_codegen SYSTEM PUBLIC ${LLVM_INCLUDE_DIRS})
target_compile_definitions(aslc_codegen PUBLIC ${LLVM_DEFINITIONS})
llvm_map_components_to_libnames(llvm_libs core support irreader bitreader bitwriter linker ipo passes target
                                 armcodegen armasmparser armdesc arminfo x86codegen x86asmparser x86desc x86info)
target_link_libraries(aslc_codegen PUBLIC aslc_analysis ${llvm_libs})
# GCC 12 with the sanitizers reports a maybe-uninitialized APInt inside
# LLVM's own headers (std::optional<ConstantRange> copies): a false positive.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(aslc_codegen PRIVATE -Wno-maybe-uninitialized)
endif()
