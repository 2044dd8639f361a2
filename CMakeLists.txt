cmake_minimum_required(VERSION 3.20)
project(boomrt VERSION 0.1.0 LANGUAGES CXX)

# boomrt: a fixed-step controller library for a utility truck's boom ECU.
# Dependencies come from Debian packages only; nothing is downloaded here.

option(BOOMRT_CORE_ONLY   "Build core/ alone (bare-metal targets)" OFF)
option(BOOMRT_BUILD_TESTS "Build the test suite" ON)
option(BOOMRT_BUILD_BENCH "Build boomrt-bench (needs Google Benchmark and KDL)" ON)
option(BOOMRT_WERROR      "Treat warnings in the project's own code as errors" ON)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(BoomrtWarnings)
include(BoomrtVersion)
include(BoomrtTool)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_subdirectory(core)

if(NOT BOOMRT_CORE_ONLY)
  find_package(Threads REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
  find_package(nlohmann_json 3 REQUIRED)   # the tools' JSON output
  add_subdirectory(tool_options)
  add_subdirectory(hal)
  add_subdirectory(machine_file)
  add_subdirectory(platform)
  add_subdirectory(sim)
  add_subdirectory(cli)
  if(BOOMRT_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
  endif()
endif()

include(BoomrtInstall)
