# Tests: GoogleTest under ctest. Each area keeps its own folder and CMakeLists.txt;
# a folder is picked up when it exists, so areas grow without editing this file.
find_package(GTest REQUIRED)
include(GoogleTest)
# KDL is the independent reference of the dynamics cross-checks: a suite without it
# would pass without checking the RNE against anything, so its absence fails here.
find_package(orocos_kdl QUIET)
if(NOT orocos_kdl_FOUND)
  message(FATAL_ERROR "orocos_kdl not found: the dynamics cross-check needs it "
                      "(Debian liborocos-kdl-dev; scripts/install-deps.sh host, or cross for a cross build)")
endif()

# Support code shared by every test binary: the allocation counter (the platform's,
# which boomrt-loopbench links too) and its Eigen-aware scope.
add_library(boomrt_test_support STATIC support/alloc_counter.cpp)
target_include_directories(boomrt_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(boomrt_test_support PUBLIC Eigen3::Eigen boomrt::allocation_counter)
# Eigen checks at run time that nothing allocates while a scope forbids it.
target_compile_definitions(boomrt_test_support PUBLIC EIGEN_RUNTIME_NO_MALLOC)
boomrt_strict(boomrt_test_support)

# What the tests use to run the tools and read what they wrote: one process runner
# (through the cross build's emulator when there is one), one JSON reader
# (nlohmann-json), temporary files unique per test process.
find_package(nlohmann_json 3 REQUIRED)
add_library(boomrt_tool_test_support STATIC support/run_process.cpp support/json_read.cpp support/temp_files.cpp)
target_include_directories(boomrt_tool_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(boomrt_tool_test_support PUBLIC nlohmann_json::nlohmann_json GTest::gtest)
set(emulator_argv "")
foreach(arg ${CMAKE_CROSSCOMPILING_EMULATOR})
  string(APPEND emulator_argv "\"${arg}\",")
endforeach()
target_compile_definitions(boomrt_tool_test_support PRIVATE "BOOMRT_TEST_EMULATOR=${emulator_argv}")
boomrt_strict(boomrt_tool_test_support)

# boomrt_require_debian_python(IMPORT "module, ..." PACKAGES "python3-x ..." FOR "what needs it"):
# sets BOOMRT_DEBIAN_PYTHON3 to Debian's own python3 (the references are Debian
# packages) and fails configuring, naming the packages, when it cannot import them.
function(boomrt_require_debian_python)
  cmake_parse_arguments(ARG "" "IMPORT;PACKAGES;FOR" "" ${ARGN})
  find_program(BOOMRT_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(BOOMRT_DEBIAN_PYTHON3)
    execute_process(COMMAND ${BOOMRT_DEBIAN_PYTHON3} -c "import ${ARG_IMPORT}" RESULT_VARIABLE missing
                    OUTPUT_QUIET ERROR_QUIET)
  endif()
  if(NOT BOOMRT_DEBIAN_PYTHON3 OR missing)
    message(FATAL_ERROR "/usr/bin/python3 cannot import ${ARG_IMPORT}: ${ARG_FOR} needs it "
                        "(Debian ${ARG_PACKAGES}; scripts/install-deps.sh can)")
  endif()
endfunction()

# boomrt_add_gtest(NAME SOURCES ... [LIBS ...] [LABELS ...])
function(boomrt_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE boomrt::core boomrt_test_support boomrt_tool_test_support ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE BOOMRT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  boomrt_strict(${name})
  set(labels unit)
  if(ARG_LABELS)
    set(labels ${ARG_LABELS})
  endif()
  # gtest_discover_tests flattens a list of labels, so the labels travel as one
  # joined label ("unit-slow"): ctest -L and -LE match label regexes, so -L unit and
  # -LE slow both still select it.
  list(JOIN labels "-" label)
  gtest_discover_tests(${name} PROPERTIES LABELS "${label}" DISCOVERY_TIMEOUT 60)
endfunction()

# boomrt_add_cli_test(NAME SOURCES ... [LIBS ...] [LABELS ...]): a gtest that runs the
# boomrt tool of this build (BOOMRT_CLI) as a user does, through tests/cli/run_cli.hpp.
function(boomrt_add_cli_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  boomrt_add_gtest(${name} SOURCES ${ARG_SOURCES} LIBS ${ARG_LIBS} LABELS ${ARG_LABELS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
  target_compile_definitions(${name} PRIVATE BOOMRT_CLI="$<TARGET_FILE:boomrt>")
  add_dependencies(${name} boomrt)
endfunction()

# BOOMRT_TEST_AREAS (e.g. "core;cli") limits the build to some areas; empty = all.
set(BOOMRT_TEST_AREAS "" CACHE STRING "Test folders to build (empty: every folder)")
file(GLOB area_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${area_dirs})
  get_filename_component(area ${dir} NAME)
  if(BOOMRT_TEST_AREAS AND NOT area IN_LIST BOOMRT_TEST_AREAS)
    continue()
  endif()
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
