# machine_file/: the machine-file (TOML) loader: the shared TOML reader, the machine
# file's sections and the executive configuration built from them. Host-side code,
# outside core/ so that core never sees a parser; only what reads a machine file links
# it (boomrt-ecu, boomrt-loopbench, the scenario runner, the boomrt tool). Sources are
# picked up by folder.
file(GLOB_RECURSE BOOMRT_MACHINE_FILE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(boomrt_machine_file STATIC ${BOOMRT_MACHINE_FILE_SOURCES})
add_library(boomrt::machine_file ALIAS boomrt_machine_file)
target_include_directories(boomrt_machine_file PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(boomrt_machine_file PUBLIC boomrt::core PRIVATE PkgConfig::TOMLPP)
# Where default_machine_file.cpp looks for the default machine file, from a tool's
# directory (cmake/BoomrtTool.cmake).
target_compile_definitions(boomrt_machine_file PRIVATE
  BOOMRT_CONFIG_DIR_FROM_BINDIR="${BOOMRT_CONFIG_DIR_FROM_BINDIR}")
boomrt_strict(boomrt_machine_file)
