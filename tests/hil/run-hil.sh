#!/usr/bin/env bash
# The vcan hardware-in-the-loop suite, one command:  tests/hil/run-hil.sh [case-substring]
# - Host kernel with vcan (and root): builds boomrt-hil natively and runs it on a
#   vcan0 of its own, directly.
# - Otherwise (this project's machines: a kernel without CAN): fetches and caches
#   the Debian arm64 kernel, busybox, can-utils and libc (tests/hil/fetch-guest.sh),
#   cross-builds boomrt-hil statically for aarch64, packs an initramfs and boots it
#   under qemu-system-aarch64 (TCG). A guest that hangs is killed by the timeout.
# The guest's BOOMRT_HIL_RESULT line becomes this script's exit code.
# env: BOOMRT_CACHE (download cache, default ~/.cache/boomrt), BOOMRT_HIL_TIMEOUT
#      (seconds for the whole VM run, default 240), BOOMRT_JOBS,
#      BOOMRT_HIL_MODE=auto|vm|host (default auto).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
only="${1:-}"
export BOOMRT_CACHE="${BOOMRT_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/boomrt}"
jobs="${BOOMRT_JOBS:-2}"
timeout_s="${BOOMRT_HIL_TIMEOUT:-240}"
mode="${BOOMRT_HIL_MODE:-auto}"
log() { echo "hil: $*" >&2; }
start=$(date +%s)

# Judges a run's output: the result line must exist and report no failure.
judge() {
  local out="$1" line
  grep -a '^BOOMRT_HIL' "$out" | grep -av '^BOOMRT_HIL_RESULT' | tr -d '\r' || true
  line="$(grep -a '^BOOMRT_HIL_RESULT' "$out" | tail -n 1 | tr -d '\r' || true)"
  if [ -z "$line" ]; then
    log "no BOOMRT_HIL_RESULT line: the guest crashed, hung or never ran the tests"
    log "last lines of the console:"; tail -n 30 "$out" >&2
    echo "stage: hil FAIL (no result line) in $(( $(date +%s) - start ))s"
    return 1
  fi
  echo "$line"
  if [[ "$line" =~ fail=0\  ]] && ! [[ "$line" =~ pass=0\  ]]; then
    echo "stage: hil ok ($line) in $(( $(date +%s) - start ))s"
    return 0
  fi
  echo "stage: hil FAIL ($line) in $(( $(date +%s) - start ))s"
  return 1
}

host_has_vcan() {
  [ "$(id -u)" -eq 0 ] || return 1
  command -v ip >/dev/null || return 1
  ip link add dev boomrtprobe0 type vcan 2>/dev/null || return 1
  ip link del dev boomrtprobe0
}

if [ "$mode" = host ] || { [ "$mode" = auto ] && host_has_vcan; }; then
  log "host kernel has vcan: running directly"
  build="$root/build/hil-host"
  cmake -S "$here/guest" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build" -j "$jobs" >/dev/null
  ip link show vcan0 >/dev/null 2>&1 || ip link add dev vcan0 type vcan
  ip link set vcan0 up
  out="$(mktemp)"; trap 'rm -f "$out"' EXIT
  timeout "$timeout_s" "$build/boomrt-hil" $only | tee "$out" >/dev/null || true
  judge "$out"
  exit $?
fi

log "host kernel has no vcan: booting an arm64 Debian kernel under qemu-system-aarch64 (TCG)"
"$root/scripts/install-deps.sh" hil >&2
guest="$("$here/fetch-guest.sh" | tail -n 1)"
# shellcheck disable=SC1091
. "$guest/paths.env"
kernel="$KERNEL_DIR/boot/vmlinuz-$KERNEL_VERSION"
[ -f "$kernel" ] || { log "kernel image $kernel missing"; echo "stage: hil FAIL (no kernel)"; exit 1; }

build="$root/build/hil-aarch64"
toolchain="$root/toolchains/aarch64-linux-gnu.cmake"
[ -f "$toolchain" ] || toolchain="$here/aarch64-linux-gnu.cmake"
cmake -S "$here/guest" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_TOOLCHAIN_FILE="$toolchain" >/dev/null
cmake --build "$build" -j "$jobs" >/dev/null
initrd="$build/initrd.gz"
"$here/build-initramfs.sh" "$guest" "$build/boomrt-hil" "$initrd" "$build/boomrt-hal-unit"

append="console=ttyAMA0 panic=-1 quiet"
[ -n "$only" ] && append="$append boomrt_hil_only=$only"
out="$build/console.log"
log "booting (timeout ${timeout_s}s); console log: $out"
rc=0
timeout --kill-after=10 "$timeout_s" qemu-system-aarch64 -M virt -cpu cortex-a72 -smp 1 -m 512 \
  -nographic -no-reboot -monitor none -serial stdio -accel tcg -nic none \
  -kernel "$kernel" -initrd "$initrd" -append "$append" </dev/null >"$out" 2>&1 || rc=$?
if [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then
  log "guest did not power off within ${timeout_s}s: killed"
fi
judge "$out"
