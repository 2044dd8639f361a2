# Cortex-M7 test image: core/ linked into a bare-metal program the way a firmware
# project would consume it (add_subdirectory of core/), with start-up code and a
# linker script for the MPS2 AN500 board that qemu-system-arm emulates.
#   cmake -S toolchains/cortex-m7 -B build/cortex-m7/image \
#         --toolchain toolchains/cortex-m7.cmake -DCMAKE_BUILD_TYPE=MinSizeRel
#   cmake --build build/cortex-m7/image && ctest --test-dir build/cortex-m7/image
# Targets: boomrt-m7-image (the ELF), image-size (text/data/bss), core-size (the
# archive), and the ctest `m7_image_qemu` that runs the image and its checks.
cmake_minimum_required(VERSION 3.20)
project(boomrt_m7_image LANGUAGES C CXX)

if(NOT CMAKE_SYSTEM_NAME STREQUAL "Generic")
  message(FATAL_ERROR "toolchains/cortex-m7 is a bare-metal project: configure it with "
                      "--toolchain toolchains/cortex-m7.cmake")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
option(BOOMRT_WERROR "Treat warnings in the project's own code as errors" ON)

set(BOOMRT_TOP ${CMAKE_CURRENT_SOURCE_DIR}/../..)
list(APPEND CMAKE_MODULE_PATH ${BOOMRT_TOP}/cmake)
include(BoomrtWarnings)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_subdirectory(${BOOMRT_TOP}/core ${CMAKE_CURRENT_BINARY_DIR}/core)

set(linker_script ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an500.ld)
add_executable(boomrt-m7-image main.cpp startup.cpp semihosting.cpp)
set_target_properties(boomrt-m7-image PROPERTIES SUFFIX ".elf" LINK_DEPENDS ${linker_script})
target_compile_options(boomrt-m7-image PRIVATE -fno-exceptions -fno-rtti)
target_link_libraries(boomrt-m7-image PRIVATE boomrt::core)
# Own start-up code (startup.cpp), so no crt0; newlib-nano's libc and libm for
# memcpy/memset and sin/cos/sqrt only.
target_link_options(boomrt-m7-image PRIVATE -nostartfiles -T${linker_script}
                    -Wl,-Map=$<TARGET_FILE_DIR:boomrt-m7-image>/boomrt-m7-image.map
                    -Wl,--print-memory-usage)
boomrt_strict(boomrt-m7-image)

add_custom_target(image-size
  COMMAND ${CMAKE_SIZE} $<TARGET_FILE:boomrt-m7-image>
  DEPENDS boomrt-m7-image
  COMMENT "text/data/bss of the Cortex-M7 image")

# Runs the image on an emulated Cortex-M7 (Debian package qemu-system-arm); the
# image reports through semihosting and its exit status is the result.
find_program(BOOMRT_QEMU_SYSTEM_ARM NAMES qemu-system-arm)
enable_testing()
if(BOOMRT_QEMU_SYSTEM_ARM)
  add_test(NAME m7_image_qemu
           COMMAND ${BOOMRT_QEMU_SYSTEM_ARM} -M mps2-an500 -nographic -monitor none
                   -serial null -semihosting-config enable=on,target=native
                   -kernel $<TARGET_FILE:boomrt-m7-image>)
  set_tests_properties(m7_image_qemu PROPERTIES TIMEOUT 120 LABELS unit
                       PASS_REGULAR_EXPRESSION "all checks passed"
                       FAIL_REGULAR_EXPRESSION "FAIL")
else()
  message(WARNING "qemu-system-arm not found: the Cortex-M7 image is built but not run")
endif()
