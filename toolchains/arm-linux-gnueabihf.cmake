# 32-bit ARM Linux ECUs with hardware floating point (ARMv7-A, Cortex-A7/A9 class),
# Debian's crossbuild-essential-armhf (defaults: -march=armv7-a -mfpu=vfpv3-d16 -mthumb).
#   cmake --preset armhf   (or -DCMAKE_TOOLCHAIN_FILE=toolchains/arm-linux-gnueabihf.cmake)
# Target libraries: dpkg --add-architecture armhf && apt-get install libgtest-dev:armhf ...
# Tests run under qemu-arm (Debian package qemu-user).
set(CMAKE_SYSTEM_PROCESSOR armv7l)
set(BOOMRT_TARGET_TRIPLE arm-linux-gnueabihf)
set(BOOMRT_QEMU_NAME qemu-arm)
include(${CMAKE_CURRENT_LIST_DIR}/linux-multiarch.cmake)
