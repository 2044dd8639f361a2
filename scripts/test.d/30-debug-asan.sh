#!/usr/bin/env bash
# Host debug build under AddressSanitizer + UndefinedBehaviorSanitizer (preset
# debug-asan): every ctest test except the hil and slow labels. Any sanitizer report
# aborts the test that triggered it, so the stage fails.
set -euo pipefail
: "${BOOMRT_ROOT:=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}"
: "${BOOMRT_JOBS:=$(nproc)}"
cd "$BOOMRT_ROOT"
scripts/install-deps.sh host can

# halt/abort on the first report; leaks count as failures; catch use-after-return.
export ASAN_OPTIONS="abort_on_error=1:halt_on_error=1:detect_leaks=1:detect_stack_use_after_return=1:strict_init_order=1:check_initialization_order=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"

start=$(date +%s)
cmake --preset debug-asan >/dev/null || { echo "stage: asan FAILED: configure"; exit 1; }
cmake --build --preset debug-asan -j "$BOOMRT_JOBS" || { echo "stage: asan FAILED: build"; exit 1; }
built=$(( $(date +%s) - start ))

log="$(mktemp)"
trap 'rm -f "$log"' EXIT
set +e
ctest --preset debug-asan -j "$BOOMRT_JOBS" 2>&1 | tee "$log"
rc=${PIPESTATUS[0]}
set -e
result="$(grep -E '^[0-9]+% tests passed' "$log" | tail -n 1)"
secs=$(( $(date +%s) - start ))
if [ "$rc" -ne 0 ]; then
  echo "stage: asan FAILED: ${result:-ctest exit $rc} (asan+ubsan, build ${built}s, total ${secs}s)"
  exit 1
fi
echo "stage: asan ${result} (asan+ubsan, build ${built}s, total ${secs}s)"
