#!/usr/bin/env bash
# The one command that builds boomrt and runs every test: the host build and its
# ctest suite (unit, cross-check, property and HIL tests), then each further stage
# in scripts/test.d/ (sanitizers, cross builds, fuzzing), in name order.
# Prints one line per stage; exits non-zero if any stage fails.
# usage: scripts/test.sh [--only STAGE_SUBSTRING]
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
only=""
if [ "${1:-}" = "--only" ]; then only="${2:-}"; fi
export BOOMRT_ROOT="$root"
export BOOMRT_JOBS="${BOOMRT_JOBS:-$(nproc)}"
export BOOMRT_CACHE="${BOOMRT_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/boomrt}"
mkdir -p "$BOOMRT_CACHE" build/logs
# Every compile goes through ccache, its cache in BOOMRT_CACHE (outside the tree), so
# a second run of the same sources in any clone recompiles only what changed. Paths
# under the clone are hashed relative to it (CCACHE_BASEDIR).
if scripts/install-deps.sh cache >/dev/null && command -v ccache >/dev/null; then
  export CCACHE_DIR="$BOOMRT_CACHE/ccache" CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=true CCACHE_MAXSIZE=5G
  export CMAKE_C_COMPILER_LAUNCHER=ccache CMAKE_CXX_COMPILER_LAUNCHER=ccache
  ccache --zero-stats >/dev/null
fi
failed=0
summary=()
for stage in scripts/test.d/*.sh; do
  name="$(basename "$stage" .sh)"
  if [ -n "$only" ] && [[ "$name" != *"$only"* ]]; then continue; fi
  log="build/logs/$name.log"
  start=$(date +%s)
  if bash "$stage" >"$log" 2>&1; then
    status=PASS
  else
    status=FAIL
    failed=$((failed + 1))
  fi
  secs=$(( $(date +%s) - start ))
  last="$(grep -E '^(stage:|[0-9]+% tests passed|[0-9]+ passed, [0-9]+ failed)' "$log" | tail -n 1)"
  line="$(printf '%-4s %-24s %5ss  %s' "$status" "$name" "$secs" "$last")"
  echo "$line"
  summary+=("$line")
  if [ "$status" = FAIL ]; then
    echo "---- last 40 lines of $log ----"
    tail -n 40 "$log"
    echo "----"
  fi
done
echo "==== summary ===="
printf '%s\n' "${summary[@]}"
passed=$(( ${#summary[@]} - failed ))
command -v ccache >/dev/null && [ -n "${CCACHE_DIR:-}" ] &&
  echo "ccache: $(ccache --print-stats 2>/dev/null | awk -F'\t' '$1=="direct_cache_hit"||$1=="preprocessed_cache_hit"{h+=$2} $1=="cache_miss"{m=$2} END{printf "%d hits, %d misses", h, m}')"
echo "stages: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
