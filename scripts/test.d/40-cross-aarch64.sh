#!/usr/bin/env bash
# aarch64-linux-gnu cross build of the whole tree (preset aarch64; benchmarks off)
# and its ctest suite run under qemu-aarch64 through CMAKE_CROSSCOMPILING_EMULATOR.
# hil and slow labels are excluded (qemu-user cannot reach vcan: the HIL stage runs
# those in a VM). Target libraries come from Debian multiarch (scripts/deps/cross.txt).
set -euo pipefail
: "${BOOMRT_ROOT:=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}"
: "${BOOMRT_JOBS:=$(nproc)}"
cd "$BOOMRT_ROOT"
exec bash toolchains/cross-test.sh aarch64 arm64 AArch64 qemu-aarch64
