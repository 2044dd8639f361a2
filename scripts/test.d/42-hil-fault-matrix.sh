#!/usr/bin/env bash
# The HIL fault matrix: ctest hil_fault_matrix of the aarch64 tree, which
# boots the arm64 VM with vcan and runs that tree's boomrt (the plant) and boomrt-ecu
# as two processes through every fault case (tests/hil/fault-matrix/README.md).
# Runs after 40-cross-aarch64, whose build it reuses; alone (--only 42) it builds
# just the two programs with the same preset.
set -euo pipefail
: "${BOOMRT_ROOT:=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}"
: "${BOOMRT_JOBS:=$(nproc)}"
cd "$BOOMRT_ROOT"
bin=build/aarch64
start=$(date +%s)
if [ ! -x "$bin/cli/boomrt" ] || [ ! -x "$bin/platform/boomrt-ecu" ] || [ ! -f "$bin/CTestTestfile.cmake" ]; then
  # Multiarch first (as the cross stage does): apt cannot see the :arm64 packages without it.
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  for a in arm64 armhf; do
    dpkg --print-foreign-architectures | grep -qx "$a" || "${sudo_cmd[@]}" dpkg --add-architecture "$a"
  done
  scripts/install-deps.sh cross can
  cmake --preset aarch64 >/dev/null || { echo "stage: hil-fault-matrix FAILED: configure"; exit 1; }
fi
# Up to date with the tree (a no-op after the cross stage).
cmake --build "$bin" --target boomrt boomrt-ecu -j "$BOOMRT_JOBS" >/dev/null ||
  { echo "stage: hil-fault-matrix FAILED: build"; exit 1; }
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
set +e
ctest --test-dir "$bin" -R "^hil_fault_matrix$" -V 2>&1 | tee "$log"
rc=${PIPESTATUS[0]}
set -e
result="$(grep -ao 'BOOMRT_HIL_RESULT[^"]*' "$log" | tail -n 1)"
secs=$(( $(date +%s) - start ))
if [ "$rc" -ne 0 ] || ! grep -q '^100% tests passed' "$log"; then
  echo "stage: hil-fault-matrix FAILED: ${result:-no result} (ctest exit $rc, ${secs}s)"
  exit 1
fi
echo "stage: hil-fault-matrix ok: ${result} (${secs}s)"
