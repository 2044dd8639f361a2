#!/usr/bin/env bash
# Cortex-M7 bare-metal build of core/ (preset cortex-m7, arm-none-eabi, MinSizeRel):
#  1. the core archive: size report (text/data/bss) and a check that no object in it
#     references the heap, exceptions or RTTI;
#  2. the test image toolchains/cortex-m7 (core linked with --gc-sections, newlib-nano):
#     its size, the same symbol check on the linked ELF, and a run under
#     qemu-system-arm -M mps2-an500 whose on-target checks must pass;
#  3. when the host CLI is built (stage 10), the target's joint forces must equal
#     `boomrt dynamics --json` on the host for the same state.
set -euo pipefail
: "${BOOMRT_ROOT:=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}"
: "${BOOMRT_JOBS:=$(nproc)}"
cd "$BOOMRT_ROOT"
scripts/install-deps.sh cortex-m7
fail() { echo "stage: cortex-m7 FAILED: $*"; exit 1; }

start=$(date +%s)
cmake --preset cortex-m7 >/dev/null || fail "configure (preset cortex-m7)"
cmake --build --preset cortex-m7 -j "$BOOMRT_JOBS" || fail "build of core/ (preset cortex-m7)"
archive=build/cortex-m7/core/libboomrt_core.a
[ -f "$archive" ] || fail "no $archive"

# Heap, exception and RTTI machinery, defined or referenced anywhere.
forbidden='(^|[^_[:alnum:]])(malloc|calloc|realloc|free|_malloc_r|_free_r|_sbrk|__cxa_throw|__cxa_allocate_exception|__cxa_begin_catch|__gxx_personality_v0|_Unwind_Resume|__cxa_guard_acquire|__cxa_atexit)([^_[:alnum:]]|$)|operator new|operator delete|typeinfo for'
check_symbols() {  # FILE
  local hits
  hits="$(arm-none-eabi-nm -C "$1" 2>/dev/null | grep -E "$forbidden" || true)"
  if [ -n "$hits" ]; then
    echo "$hits"
    fail "$1 has heap/exception/RTTI symbols"
  fi
  echo "symbols: $1: no heap, exception or RTTI symbols"
}

echo "== core archive (per object, then total)"
arm-none-eabi-size -t "$archive"
read -r core_text core_data core_bss _ < <(arm-none-eabi-size -t "$archive" | awk '/\(TOTALS\)/ {print $1, $2, $3}')
check_symbols "$archive"

# The image: same toolchain and build type as the preset.
img=build/cortex-m7/image
cmake -S toolchains/cortex-m7 -B "$img" --toolchain "$BOOMRT_ROOT/toolchains/cortex-m7.cmake" \
      -DCMAKE_BUILD_TYPE=MinSizeRel >/dev/null || fail "configure of the image"
cmake --build "$img" -j "$BOOMRT_JOBS" || fail "build of the image"
elf="$img/boomrt-m7-image.elf"
echo "== image"
arm-none-eabi-size "$elf"
read -r img_text img_data img_bss _ < <(arm-none-eabi-size "$elf" | awk 'NR == 2 {print $1, $2, $3}')
check_symbols "$elf"

log="$(mktemp)"
trap 'rm -f "$log"' EXIT
set +e
ctest --test-dir "$img" --output-on-failure -V 2>&1 | tee "$log"
rc=${PIPESTATUS[0]}
set -e
[ "$rc" -eq 0 ] || fail "the image's checks under qemu-system-arm (mps2-an500)"
stack="$(sed -n 's/.*stack used \[bytes\]: \([0-9]*\).*/\1/p' "$log" | tail -n 1)"

# Same joint forces as the host build, to the last printed digit.
host_cli="${BOOMRT_HOST_CLI:-build/release/cli/boomrt}"  # stage 10 builds it
host_check="host CLI not built, not compared"
if [ -x "$host_cli" ]; then
  target_tau="$(sed -n 's/.*tau (double) \[N m, N\]: //p' "$log" | tail -n 1)"
  host_json="$("$host_cli" dynamics --config config/f450_boom.toml --q 0.3,0.26,0.5,0.6,-0.4 \
               --qd 0.1,-0.2,0.15,0.05,0.3 --qdd 0.5,-0.4,0.3,0.2,-0.6 --json)" ||
    fail "host CLI: boomrt dynamics failed"
  python3 - "$target_tau" "$host_json" <<'PY' || fail "target joint forces differ from the host's"
import json, sys
target = [float(x) for x in sys.argv[1].split()]
host = json.loads(sys.argv[2])["tau"]
worst = max(abs(t - h) / max(1.0, abs(h)) for t, h in zip(target, host))
print(f"target vs host tau: {len(target)} joints, worst relative difference {worst:.2e}")
sys.exit(0 if len(target) == len(host) == 5 and worst < 1e-9 else 1)
PY
  host_check="tau equals host"
fi

secs=$(( $(date +%s) - start ))
echo "stage: cortex-m7 core text=$core_text data=$core_data bss=$core_bss; image text=$img_text data=$img_data bss=$img_bss stack=${stack}B; qemu mps2-an500 checks passed; $host_check (${secs}s)"
