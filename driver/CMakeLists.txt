# The aslc command: a thin layer that parses flags and calls the libraries.
add_executable(aslc main.cpp CommandLine.cpp FrontendCommands.cpp CodegenCommands.cpp Json.cpp Pipeline.cpp RemoteEnvironment.cpp RunAgent.cpp)
target_include_directories(aslc PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(aslc PRIVATE ASLC_VERSION="${PROJECT_VERSION}"
  ASLC_SOURCE_TARGETS_DIR="${PROJECT_SOURCE_DIR}/targets")
target_link_libraries(aslc PRIVATE aslc_maze_format aslc_codegen aslc_analysis aslc_frontend aslc_support)
aslc_warnings(aslc)
