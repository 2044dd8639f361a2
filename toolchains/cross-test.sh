#!/usr/bin/env bash
# Cross build of one Linux target and its ctest suite under qemu-user; the body of
# scripts/test.d/40-cross-aarch64.sh and 45-cross-armhf.sh.
# usage: toolchains/cross-test.sh PRESET DEBIAN_ARCH ELF_MACHINE QEMU [CTEST_ARGS...]
#   e.g. toolchains/cross-test.sh aarch64 arm64 AArch64 qemu-aarch64 -L unit
# Prints a final `stage:` line; exits non-zero on any failure.
set -euo pipefail
if [ $# -lt 4 ]; then
  echo "usage: $0 PRESET DEBIAN_ARCH ELF_MACHINE QEMU [CTEST_ARGS...]" >&2
  exit 2
fi
preset="$1" arch="$2" machine="$3" qemu="$4"
shift 4
: "${BOOMRT_ROOT:=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}"
: "${BOOMRT_JOBS:=$(nproc)}"
cd "$BOOMRT_ROOT"
bin="build/$preset"

# Multiarch must be enabled before apt can see the :arm64/:armhf packages of the
# list; install-deps.sh then runs apt-get update itself when it installs anything.
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
for a in arm64 armhf; do
  if ! dpkg --print-foreign-architectures | grep -qx "$a"; then
    "${sudo_cmd[@]}" dpkg --add-architecture "$a"
  fi
done
scripts/install-deps.sh cross can

start=$(date +%s)
cmake --preset "$preset" >/dev/null || { echo "stage: cross-$preset FAILED: configure"; exit 1; }
cmake --build --preset "$preset" -j "$BOOMRT_JOBS" || { echo "stage: cross-$preset FAILED: build"; exit 1; }
built=$(( $(date +%s) - start ))

# Every executable of the build must be a target binary, not a host one.
wrong=0
checked=0
while IFS= read -r exe; do
  readelf -h "$exe" >/dev/null 2>&1 || continue  # scripts, not programs
  checked=$((checked + 1))
  if ! readelf -h "$exe" | grep -q "Machine:.*$machine"; then
    echo "cross-test: $exe is not a $machine binary" >&2
    wrong=$((wrong + 1))
  fi
done < <(find "$bin" -path "$bin/CMakeFiles" -prune -o -type f -perm -u+x -print)
if [ "$wrong" -ne 0 ] || [ "$checked" -eq 0 ]; then
  echo "stage: cross-$preset FAILED: $wrong of $checked executables are not $machine"
  exit 1
fi

# The tests that start a tool (tests/cli, tests/sim, tests/platform) run it through
# CMAKE_CROSSCOMPILING_EMULATOR (tests/support/run_process): qemu-user cannot exec a
# foreign binary by itself (no binfmt_misc here).
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
set +e
ctest --preset "$preset" -j "$BOOMRT_JOBS" "$@" 2>&1 | tee "$log"
rc=${PIPESTATUS[0]}
set -e
result="$(grep -E '^[0-9]+% tests passed' "$log" | tail -n 1)"
secs=$(( $(date +%s) - start ))
if [ "$rc" -ne 0 ]; then
  echo "stage: cross-$preset FAILED: ${result:-ctest exit $rc} (under $qemu, build ${built}s, total ${secs}s)"
  exit 1
fi
echo "stage: cross-$preset ${result} under $qemu ($checked $machine executables, build ${built}s, total ${secs}s)"
