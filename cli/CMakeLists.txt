# cli/: the `boomrt` command-line tool: argument handling and the dynamics, loads,
# envelope and sim commands. The scenario runner behind `boomrt sim` is sim/runner/.
file(GLOB BOOMRT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_executable(boomrt ${BOOMRT_CLI_SOURCES})
target_include_directories(boomrt PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(boomrt PRIVATE boomrt::core boomrt::machine_file boomrt::sim_runner boomrt::platform
  boomrt::tool_options)
boomrt_tool(boomrt)
boomrt_strict(boomrt)
