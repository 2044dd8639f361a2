# Shared part of the Debian multiarch Linux toolchains (aarch64-linux-gnu.cmake,
# arm-linux-gnueabihf.cmake). The including file sets BOOMRT_TARGET_TRIPLE,
# BOOMRT_QEMU_NAME and CMAKE_SYSTEM_PROCESSOR first.
#
# Debian puts a foreign architecture's libraries in /usr/lib/<triple> (multiarch,
# `dpkg --add-architecture`, `apt-get install libfoo-dev:<arch>`) and the cross
# compiler's own libc/libstdc++ in /usr/<triple>; headers that do not depend on the
# architecture (Eigen) are shared with the host. No sysroot is needed.
set(CMAKE_SYSTEM_NAME Linux)

# Compilers by triple name, found on PATH: no absolute paths (crossbuild-essential-*).
set(CMAKE_C_COMPILER ${BOOMRT_TARGET_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${BOOMRT_TARGET_TRIPLE}-g++)
# The compiler reports /usr/lib/<triple> as an implicit link directory; CMake derives
# CMAKE_LIBRARY_ARCHITECTURE from it, so find_package() looks in /usr/lib/<triple>/cmake
# (GTest, orocos_kdl) before anything arch-independent (/usr/share/eigen3/cmake).

# Search the cross toolchain's tree first, then the multiarch tree rooted at /.
# Programs (pkg-config, qemu, python) always come from the host.
set(CMAKE_FIND_ROOT_PATH /usr/${BOOMRT_TARGET_TRIPLE} /)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# pkg-config (toml++): read only the target's .pc files. This file is read at every
# configure, so the environment is set each time pkg_check_modules() runs.
set(ENV{PKG_CONFIG_LIBDIR} "/usr/lib/${BOOMRT_TARGET_TRIPLE}/pkgconfig:/usr/share/pkgconfig")
set(ENV{PKG_CONFIG_PATH} "")

# Run target binaries (gtest discovery, ctest) under qemu-user. -L points the
# emulated dynamic loader at the cross libc; the multiarch libraries in
# /lib/<triple> are found through qemu's fallback to the host file system.
find_program(BOOMRT_QEMU_USER NAMES ${BOOMRT_QEMU_NAME})
if(BOOMRT_QEMU_USER)
  set(CMAKE_CROSSCOMPILING_EMULATOR "${BOOMRT_QEMU_USER};-L;/usr/${BOOMRT_TARGET_TRIPLE}"
      CACHE STRING "Runs target binaries on the build host" FORCE)
else()
  message(WARNING "${BOOMRT_QEMU_NAME} not found (Debian package qemu-user): "
                  "cross-built tests cannot run on this host")
endif()

# binutils of the target, for size reports and symbol checks.
find_program(CMAKE_SIZE NAMES ${BOOMRT_TARGET_TRIPLE}-size size)
find_program(CMAKE_NM NAMES ${BOOMRT_TARGET_TRIPLE}-nm nm)
