# Bare-metal Cortex-M7 with the double-precision FPU (STM32F7/H7, i.MX RT class):
# Debian's gcc-arm-none-eabi + libstdc++-arm-none-eabi-newlib. Builds core/ alone
# (BOOMRT_CORE_ONLY) as a static library; toolchains/cortex-m7/ links it into a
# small firmware image.
#   cmake --preset cortex-m7   (or -DCMAKE_TOOLCHAIN_FILE=toolchains/cortex-m7.cmake)
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR cortex-m7)
set(BOOMRT_TARGET_TRIPLE arm-none-eabi)

# Compilers by triple name, found on PATH: no absolute paths.
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
# Nothing can be linked without a linker script and startup code: CMake's compiler
# checks build a static library instead of an executable.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# Core, FPU and float ABI must agree across every object and the newlib multilib
# (thumb/v7e-m+dp/hard). Sections per function/object let --gc-sections drop what
# the firmware does not call.
set(BOOMRT_M7_CPU_FLAGS "-mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard -mthumb")
set(CMAKE_C_FLAGS_INIT "${BOOMRT_M7_CPU_FLAGS} -ffunction-sections -fdata-sections")
# No exceptions, no RTTI; no guard variables (single-threaded start-up) and no
# atexit registration of static destructors (firmware never exits).
set(CMAKE_CXX_FLAGS_INIT "${BOOMRT_M7_CPU_FLAGS} -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit")
set(CMAKE_ASM_FLAGS_INIT "${BOOMRT_M7_CPU_FLAGS}")
# newlib-nano with system-call stubs; unreferenced sections are dropped.
set(CMAKE_EXE_LINKER_FLAGS_INIT "${BOOMRT_M7_CPU_FLAGS} -specs=nano.specs -specs=nosys.specs -Wl,--gc-sections")

# Only core/ is portable to bare metal.
set(BOOMRT_CORE_ONLY ON CACHE BOOL "Build core/ alone (bare-metal targets)" FORCE)
set(BOOMRT_BUILD_TESTS OFF CACHE BOOL "Build the test suite" FORCE)
set(BOOMRT_BUILD_BENCH OFF CACHE BOOL "Build boomrt-bench" FORCE)

# Libraries and headers of the target come from the compiler's own tree; Eigen is
# header-only and arch-independent, so its CMake package is taken from the host
# (/usr/share/eigen3/cmake, Debian's libeigen3-dev).
set(CMAKE_FIND_ROOT_PATH /usr/lib/arm-none-eabi)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
list(APPEND CMAKE_PREFIX_PATH /usr)

# binutils of the target: core/'s `core-size` target and the symbol check use them.
find_program(CMAKE_SIZE NAMES arm-none-eabi-size)
find_program(CMAKE_NM NAMES arm-none-eabi-nm)
find_program(CMAKE_OBJCOPY NAMES arm-none-eabi-objcopy)
