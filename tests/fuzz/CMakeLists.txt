# Fuzzing the CAN receive path.
# - Standalone (scripts/test.d/60-fuzz.sh: cmake -S tests/fuzz -B build/fuzz with
#   CMAKE_CXX_COMPILER=clang++): the libFuzzer target fuzz_can_rx, built with
#   -fsanitize=fuzzer,address,undefined, and the seed-corpus generator.
# - Inside the project's tree (any compiler): the same target linked to a replay
#   main(), run by ctest over the generated seed corpus and regressions/ (inputs
#   that once failed, kept so they never fail again).
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.20)
  project(boomrt_fuzz LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "tests/fuzz needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(BOOMRT_WERROR ON)
  list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/../../cmake)
  include(BoomrtWarnings)
  # The CAN codec is header-only templates over <cstdint>/<array>/<cmath>:
  # the fuzzer compiles it from core's headers with its own instrumentation.
  set(boomrt_core_include ${CMAKE_CURRENT_SOURCE_DIR}/../../core/include)
  # The headers declare the shipped messages' instantiations extern; core/src/can defines
  # them (the CAN area depends on no other), compiled here with the same instrumentation.
  file(GLOB boomrt_can_sources ${CMAKE_CURRENT_SOURCE_DIR}/../../core/src/can/*.cpp)
  set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)

  add_executable(fuzz_can_rx fuzz_can_rx.cpp ${boomrt_can_sources})
  target_include_directories(fuzz_can_rx PRIVATE ${boomrt_core_include})
  target_compile_options(fuzz_can_rx PRIVATE -g -O1 -fsanitize=fuzzer ${sanitizers})
  target_link_options(fuzz_can_rx PRIVATE -fsanitize=fuzzer ${sanitizers})
  boomrt_strict(fuzz_can_rx)

  add_executable(make_seed_corpus make_seed_corpus.cpp ${boomrt_can_sources})
  target_include_directories(make_seed_corpus PRIVATE ${boomrt_core_include})
  target_compile_options(make_seed_corpus PRIVATE ${sanitizers})
  target_link_options(make_seed_corpus PRIVATE ${sanitizers})
  boomrt_strict(make_seed_corpus)
  return()
endif()

add_executable(make_seed_corpus make_seed_corpus.cpp)
target_link_libraries(make_seed_corpus PRIVATE boomrt::core)
boomrt_strict(make_seed_corpus)

add_executable(fuzz_can_replay fuzz_can_rx.cpp replay_main.cpp)
target_link_libraries(fuzz_can_replay PRIVATE boomrt::core)
boomrt_strict(fuzz_can_replay)

# sh -c tests run target binaries themselves: in a cross build, through the emulator.
set(run_target "")
if(CMAKE_CROSSCOMPILING AND CMAKE_CROSSCOMPILING_EMULATOR)
  foreach(arg IN LISTS CMAKE_CROSSCOMPILING_EMULATOR)
    string(APPEND run_target "'${arg}' ")
  endforeach()
endif()
set(seed_dir ${CMAKE_CURRENT_BINARY_DIR}/seed_corpus)
add_test(NAME fuzz_can_seed_replay
  COMMAND sh -c "mkdir -p '${seed_dir}' && ${run_target}'$<TARGET_FILE:make_seed_corpus>' '${seed_dir}' && ${run_target}'$<TARGET_FILE:fuzz_can_replay>' '${seed_dir}'/* '${CMAKE_CURRENT_SOURCE_DIR}'/regressions/*")
set_tests_properties(fuzz_can_seed_replay PROPERTIES LABELS "unit;fuzz")
