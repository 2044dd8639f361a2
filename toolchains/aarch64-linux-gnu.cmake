# 64-bit ARM Linux ECUs (Cortex-A53/A72 class), Debian's crossbuild-essential-arm64.
#   cmake --preset aarch64   (or -DCMAKE_TOOLCHAIN_FILE=toolchains/aarch64-linux-gnu.cmake)
# Target libraries: dpkg --add-architecture arm64 && apt-get install libgtest-dev:arm64 ...
# (scripts/deps/cross.txt). Tests run under qemu-aarch64 (Debian package qemu-user).
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(BOOMRT_TARGET_TRIPLE aarch64-linux-gnu)
set(BOOMRT_QEMU_NAME qemu-aarch64)
include(${CMAKE_CURRENT_LIST_DIR}/linux-multiarch.cmake)
