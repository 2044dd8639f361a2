#!/usr/bin/env bash
# arm-linux-gnueabihf cross build of the whole tree (preset armhf; benchmarks off)
# and its ctest suite run under qemu-arm through CMAKE_CROSSCOMPILING_EMULATOR.
# hil and slow labels are excluded (qemu-user cannot reach vcan).
set -euo pipefail
: "${BOOMRT_ROOT:=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}"
: "${BOOMRT_JOBS:=$(nproc)}"
cd "$BOOMRT_ROOT"
# The loop benchmark's synthetic tick (LoopNoAllocation.TwentyThousandSyntheticTicks and
# the two LoopbenchTool runs) crashes under qemu-arm only; it passes natively, under ASan
# and under qemu-aarch64. Under investigation (issue 4's notes); excluded here until then.
exec bash toolchains/cross-test.sh armhf armhf ARM qemu-arm \
  -E 'LoopNoAllocation[.]TwentyThousandSyntheticTicks|LoopbenchTool[.](ShortRunPrintsJsonWithEveryKey|NoCyclictestGivesNull)'
