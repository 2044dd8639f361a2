#!/usr/bin/env bash
# libFuzzer over the CAN receive path (dispatcher, every decoder, E2E receiver)
# with AddressSanitizer and UndefinedBehaviorSanitizer: a bounded number of
# executions from a seed corpus of valid boomrt traffic. Fails on any crash,
# sanitizer report or invariant violation (the target aborts).
# Env: BOOMRT_FUZZ_RUNS (default 200000), BOOMRT_ROOT, BOOMRT_JOBS.
set -euo pipefail
cd "${BOOMRT_ROOT:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}"
scripts/install-deps.sh fuzz || { echo "stage: fuzz FAILED: install-deps fuzz"; exit 1; }
runs="${BOOMRT_FUZZ_RUNS:-200000}"
cxx="$(command -v clang++ || command -v clang++-14 || true)"
[ -n "$cxx" ] || { echo "stage: fuzz FAILED: no clang++"; exit 1; }
build=build/fuzz
cmake -S tests/fuzz -B "$build" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=Release >/dev/null \
  || { echo "stage: fuzz FAILED: configure"; exit 1; }
cmake --build "$build" -j "${BOOMRT_JOBS:-2}" || { echo "stage: fuzz FAILED: build"; exit 1; }
seeds="$build/seeds"
corpus="$build/corpus"
rm -rf "$seeds" "$corpus" "$build"/crash-* "$build"/leak-* "$build"/timeout-*
mkdir -p "$seeds" "$corpus"
"$build/make_seed_corpus" "$seeds" || { echo "stage: fuzz FAILED: seed corpus"; exit 1; }
log="$build/fuzz.log"
set +e
# -seed fixed: the same executions every run. New inputs go to $corpus (a scratch
# dir; the seeds stay as generated). Reproducers land in $build/.
UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ASAN_OPTIONS=detect_leaks=1 \
  "$build/fuzz_can_rx" -runs="$runs" -seed=1 -max_len=1024 -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$build/" "$corpus" "$seeds" tests/fuzz/regressions >"$log" 2>&1
rc=$?
set -e
tail -n 15 "$log"
execs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)"
if [ "$rc" -ne 0 ] || grep -qE "ERROR: AddressSanitizer|runtime error:|invariant violated|deadly signal" "$log"; then
  echo "stage: fuzz FAILED after ${execs:-?} execs (exit $rc); reproducer: $(ls "$build"/crash-* 2>/dev/null | head -n 1)"
  exit 1
fi
if [ -z "$execs" ] || [ "$execs" -lt "$runs" ]; then
  echo "stage: fuzz FAILED: ran ${execs:-0} of $runs execs"
  exit 1
fi
echo "stage: fuzz can-rx $execs execs, no crash"
