# Latency bounds from the machine code: the rp2040 agent object decoded with
# LLVM's MC disassembler, control-flow and call graphs, the cycle tables of
# the two timing models (silicon, emulator), worst-case cycles per phase.
find_package(LLVM 19.1 REQUIRED CONFIG HINTS /usr/lib/llvm-19/lib/cmake/llvm)
aslc_library(aslc_timing ThumbCode.cpp ControlFlow.cpp CycleTable.cpp Latency.cpp LoopBounds.cpp StackDepth.cpp)
target_include_directories(aslc_timing SYSTEM PUBLIC ${LLVM_INCLUDE_DIRS})
target_compile_definitions(aslc_timing PUBLIC ${LLVM_DEFINITIONS})
llvm_map_components_to_libnames(timing_llvm_libs support mc mcdisassembler object armdisassembler armdesc arminfo armutils)
target_link_libraries(aslc_timing PUBLIC ${timing_llvm_libs})
