# The HIL guest programs: a standalone project, cross-built for aarch64 and linked
# statically so they run in the initramfs without a libc. It compiles the HAL and
# the core's CAN codec from the source tree (no toml++, GoogleTest or other
# target libraries needed).
#   cmake -S tests/hil/guest -B build/hil-aarch64 -DCMAKE_TOOLCHAIN_FILE=toolchains/aarch64-linux-gnu.cmake
cmake_minimum_required(VERSION 3.20)
project(boomrt_hil_guest LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
get_filename_component(BOOMRT_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../../.. ABSOLUTE)
set(BOOMRT_WERROR ON)
include(${BOOMRT_ROOT}/cmake/BoomrtWarnings.cmake)

file(GLOB BOOMRT_HAL_SOURCES ${BOOMRT_ROOT}/hal/src/hal/*.cpp)
file(GLOB BOOMRT_CAN_SOURCES ${BOOMRT_ROOT}/core/src/can/*.cpp)
add_executable(boomrt-hil hil_main.cpp hil_support.cpp hil_backend_cases.cpp hil_e2e_cases.cpp
               ${BOOMRT_HAL_SOURCES} ${BOOMRT_CAN_SOURCES})
target_include_directories(boomrt-hil PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${BOOMRT_ROOT}/hal/include ${BOOMRT_ROOT}/core/include)
# Eigen is header-only and architecture-independent; the CAN codec does not use it,
# but core headers may, so it is on the path when present.
find_path(BOOMRT_EIGEN_DIR Eigen/Core PATHS /usr/include/eigen3 NO_CMAKE_FIND_ROOT_PATH)
if(BOOMRT_EIGEN_DIR)
  target_include_directories(boomrt-hil SYSTEM PRIVATE ${BOOMRT_EIGEN_DIR})
endif()
target_link_options(boomrt-hil PRIVATE -static)
boomrt_strict(boomrt-hil)

# The HAL's unit tests, run inside the guest too, so the SocketCAN paths that the
# host (no CAN) can only check one way also run against a kernel with CAN.
# Optional: needs the target's GoogleTest (libgtest-dev:arm64). Linked dynamically:
# the allocation counter replaces malloc, which a static glibc refuses; the
# initramfs carries libstdc++, libgcc_s and libm from the cross toolchain.
find_package(GTest QUIET)
if(GTest_FOUND)
  # tests/hal holds the devices' and clocks' tests only; the machine-file loader's
  # (tests/machine_file) need toml++ and the machine file, which the guest does not
  # carry: the host runs them.
  file(GLOB BOOMRT_HAL_TEST_SOURCES ${BOOMRT_ROOT}/tests/hal/test_*.cpp)
  add_executable(boomrt-hal-unit ${BOOMRT_HAL_TEST_SOURCES} ${BOOMRT_ROOT}/tests/support/alloc_counter.cpp
                 ${BOOMRT_ROOT}/platform/allocation_counter/allocation_counter.cpp
                 ${BOOMRT_HAL_SOURCES} ${BOOMRT_CAN_SOURCES})
  target_include_directories(boomrt-hal-unit PRIVATE ${BOOMRT_ROOT}/tests/support ${BOOMRT_ROOT}/platform/include
                             ${BOOMRT_ROOT}/hal/include ${BOOMRT_ROOT}/core/include)
  if(BOOMRT_EIGEN_DIR)
    target_include_directories(boomrt-hal-unit SYSTEM PRIVATE ${BOOMRT_EIGEN_DIR})
    target_compile_definitions(boomrt-hal-unit PRIVATE EIGEN_RUNTIME_NO_MALLOC)
  endif()
  target_link_libraries(boomrt-hal-unit PRIVATE GTest::gtest GTest::gtest_main)
  boomrt_strict(boomrt-hal-unit)
endif()
