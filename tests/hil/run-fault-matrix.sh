#!/usr/bin/env bash
# End-to-end fault injection over vcan, one command:
#   tests/hil/run-fault-matrix.sh [--write-results] [CASE[,CASE..]]
# Cross-builds `boomrt` (the plant) and `boomrt-ecu` for aarch64 and the static
# fm-act harness tool, packs them with the case scenarios (tests/hil/fault-matrix/)
# into an initramfs, boots the Debian arm64 kernel with vcan under
# qemu-system-aarch64 (TCG, 2 vCPUs) and runs every case in the guest: the plant and
# boomrt-ecu as two processes talking only over vcan0, the fault injected by the
# plant (sensor silence, frozen counter, counter jump, CRC corruption, angle jump,
# command flood) or by the harness (vcan0 down/up, SIGSTOP/SIGCONT of the ECU, the
# ECU started without sensors). Prints the fault matrix; with --write-results also
# writes it to tests/hil/fault-matrix/RESULTS.md (else to the build folder).
# The guest's BOOMRT_HIL_RESULT line becomes this script's exit code.
# env: BOOMRT_CACHE (downloads, default ~/.cache/boomrt), BOOMRT_FM_BUILD (build
#      folder, default build/hil-fault-aarch64), BOOMRT_FM_RATE (control rate of
#      both programs in the guest, default 100 Hz: an emulated aarch64 keeps neither
#      program at 1 kHz, see RESULTS.md),
#      BOOMRT_FM_MARGIN_MS (TCG jitter
#      allowance on each reaction bound, default 60), BOOMRT_FM_TIMEOUT (seconds for
#      the VM, default 900), BOOMRT_FM_PROBE=HZ[,HZ..] (boomrt-ecu alone first at
#      these rates, its loop report printed), BOOMRT_FM_NO_RT=1 (boomrt-ecu --no-rt
#      in the guest instead of SCHED_FIFO), BOOMRT_FM_SKIP_BUILD=1 (use the programs already in the
#      build folder), BOOMRT_FM_SIM + BOOMRT_FM_ECU (aarch64 boomrt and boomrt-ecu built
#      elsewhere, e.g. by the aarch64 preset: nothing is built; ctest hil_fault_matrix
#      in build/aarch64 passes its own), BOOMRT_JOBS.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
write_results=0
only=""
for a in "$@"; do
  case "$a" in
    --write-results) write_results=1 ;;
    -h|--help) sed -n '2,20p' "$0"; exit 0 ;;
    -*) echo "run-fault-matrix: unknown option $a" >&2; exit 2 ;;
    *) only="$a" ;;
  esac
done
export BOOMRT_CACHE="${BOOMRT_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/boomrt}"
jobs="${BOOMRT_JOBS:-2}"
build="${BOOMRT_FM_BUILD:-$root/build/hil-fault-aarch64}"
rate="${BOOMRT_FM_RATE:-100}"
margin="${BOOMRT_FM_MARGIN_MS:-60}"
timeout_s="${BOOMRT_FM_TIMEOUT:-900}"
log() { echo "fault-matrix: $*" >&2; }
start=$(date +%s)

"$root/scripts/install-deps.sh" hil >&2
guest="$("$here/fetch-guest.sh" | tail -n 1)"
# shellcheck disable=SC1091
. "$guest/paths.env"
kernel="$KERNEL_DIR/boot/vmlinuz-$KERNEL_VERSION"
[ -f "$kernel" ] || { log "kernel image $kernel missing"; echo "stage: hil-fault-matrix FAIL (no kernel)"; exit 1; }

sim_bin="$build/cli/boomrt"; ecu_bin="$build/platform/boomrt-ecu"
if [ -n "${BOOMRT_FM_SIM:-}" ] || [ -n "${BOOMRT_FM_ECU:-}" ]; then
  sim_bin="${BOOMRT_FM_SIM:?BOOMRT_FM_SIM must be set with BOOMRT_FM_ECU}"
  ecu_bin="${BOOMRT_FM_ECU:?BOOMRT_FM_ECU must be set with BOOMRT_FM_SIM}"
  for b in "$sim_bin" "$ecu_bin"; do
    [ -x "$b" ] || { log "$b: no such program (build the aarch64 preset first)"; echo "stage: hil-fault-matrix FAIL (no $b)"; exit 1; }
  done
  log "using the aarch64 programs $sim_bin and $ecu_bin"
elif [ "${BOOMRT_FM_SKIP_BUILD:-0}" = 1 ]; then
  log "BOOMRT_FM_SKIP_BUILD=1: using the programs already built in $build"
else
  log "cross-building boomrt and boomrt-ecu for aarch64 in $build"
  cmake -S "$root" -B "$build" -DCMAKE_TOOLCHAIN_FILE="$root/toolchains/aarch64-linux-gnu.cmake" \
    -DCMAKE_BUILD_TYPE=Release -DBOOMRT_WERROR=ON -DBOOMRT_BUILD_BENCH=OFF -DBOOMRT_BUILD_TESTS=OFF \
    "-DCMAKE_CXX_FLAGS_RELEASE=-O2 -DNDEBUG" >/dev/null
  cmake --build "$build" --target boomrt boomrt-ecu -j "$jobs" >/dev/null
fi
mkdir -p "$build/fault-matrix"
act_bin="$build/fault-matrix/fm-act"
aarch64-linux-gnu-gcc -static -O2 -std=c11 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror \
  -o "$act_bin" "$here/fault-matrix/fm_act.c"
initrd="$build/fault-matrix/initrd.gz"
"$here/build-fault-initramfs.sh" "$guest" "$sim_bin" "$ecu_bin" "$act_bin" "$initrd" "$rate"

append="console=ttyAMA0 panic=-1 quiet boomrt_fm_rate=$rate boomrt_fm_margin_ms=$margin"
[ -n "$only" ] && append="$append boomrt_fm_only=$only"
[ -n "${BOOMRT_FM_PROBE:-}" ] && append="$append boomrt_fm_probe=$BOOMRT_FM_PROBE"
no_rt=""; [ "${BOOMRT_FM_NO_RT:-0}" = 1 ] && { no_rt=1; append="$append boomrt_fm_no_rt=1"; }
out="$build/fault-matrix/console.log"
log "booting (2 vCPUs, 1 GiB, timeout ${timeout_s}s); console log: $out"
t_boot=$(date +%s)
rc=0
timeout --kill-after=10 "$timeout_s" qemu-system-aarch64 -M virt -cpu cortex-a72 -smp 2 -m 1024 \
  -nographic -no-reboot -monitor none -serial stdio -accel tcg,thread=multi -nic none \
  -kernel "$kernel" -initrd "$initrd" -append "$append" </dev/null >"$out" 2>&1 || rc=$?
vm_s=$(( $(date +%s) - t_boot ))
if [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then
  log "guest did not power off within ${timeout_s}s: killed"
fi

# The matrix, from the guest's BOOMRT_FM lines.
field() { sed -n "s/.* $1=\"\\([^\"]*\\)\".*/\\1/p; t; s/.* $1=\\([^ ]*\\).*/\\1/p" <<<"$2"; }
table="$(mktemp)"; trap 'rm -f "$table"' EXIT
{
  echo "| case | detected after | reaction | recovered | max joint move while not running | off its path while running / end error | driven periods | retried because | pass |"
  echo "|---|---|---|---|---|---|---|---|---|"
  while IFS= read -r line; do
    line="${line%$'\r'}"
    c="$(field case "$line")"
    p="$(field pass "$line")"; [ "$p" = 1 ] && p=yes || p="NO: $(field why "$line")"
    att="$(field attempts "$line")"; [ -n "$att" ] && [ "$att" != 1 ] && p="$p (attempt $att)"
    path="$(field path_dev "$line")"; end="$(field end_err "$line")"
    path="$(awk -v a="${path:-nan}" -v b="${end:-nan}" 'BEGIN { if (a == "nan" || a == "") print "-"; else printf "%.3f / %.3f rad or m", a, b }')"
    disp="$(field held_disp "$line")"; [ -n "$disp" ] || disp="$(field fault_disp "$line")"
    echo "| $c | $(field detected "$line") | $(field reaction "$line") | $(field recovered "$line") | ${disp:-?} rad or m | $path | $(field driven "$line") | $(field retries "$line") | $p |"
  done < <(grep -a '^BOOMRT_FM case=' "$out" || true)
} >"$table"
grep -a '^BOOMRT_HIL\|^BOOMRT_FM_PROBE' "$out" | grep -av '^BOOMRT_HIL_RESULT' | tr -d '\r' || true
grep -a '^BOOMRT_FM case=' "$out" | tr -d '\r' || true
echo
cat "$table"
result="$(grep -a '^BOOMRT_HIL_RESULT' "$out" | tail -n 1 | tr -d '\r' || true)"
total_s=$(( $(date +%s) - start ))
results_md="$build/fault-matrix/RESULTS.md"
[ "$write_results" = 1 ] && results_md="$here/fault-matrix/RESULTS.md"
{
  echo "# boomrt fault matrix (HIL, vcan)"
  echo
  echo "Run $(date -u '+%Y-%m-%d %H:%M UTC') by \`tests/hil/run-fault-matrix.sh\` on $(uname -m) host"
  echo "\`$(hostname)\` ($(nproc) CPUs, $(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1)):"
  echo "guest Debian arm64 kernel $KERNEL_VERSION under qemu-system-aarch64 TCG (cortex-a72, 2 vCPUs, 1 GiB),"
  echo "\`boomrt sim --can vcan0\` (the plant, vCPU 0) and \`boomrt-ecu --can vcan0 --cpu 1\` (SCHED_FIFO, locked memory${no_rt:+: no, --no-rt}) as two processes at ${rate} Hz"
  echo "(config/f450_boom.toml as tests/hil/fault-matrix/guest-machine-file.sh makes it for ${rate} Hz: computed torque at 4 rad/s, a 15 Hz estimator, the emulated ECU's fault times in seconds, input_max_age = one period)."
  echo "VM ${vm_s} s, whole run ${total_s} s. Result: ${result:-none}."
  echo
  echo "Detection: the first ControllerStatus (10 Hz, and on every change of state) the plant saw with the ECU not running after the fault"
  echo "started; bounds: the fault state machine's times from the machine file's [control.fault] and"
  echo "[control.estimator] lost_after, plus the 100 ms status period, plus a ${margin} ms margin for TCG jitter."
  echo "Driven periods: the plant's driven_while_not_running_periods (effort applied, a joint faster than"
  echo "0.01 rad/s, while the ECU reported not running). How the cases work and what the failures mean:"
  echo "tests/hil/fault-matrix/README.md."
  echo
  cat "$table"
} >"$results_md"
log "matrix written to $results_md"
if [ -z "$result" ]; then
  log "no BOOMRT_HIL_RESULT line: the guest crashed, hung or never ran the matrix; last lines:"
  tail -n 30 "$out" >&2
  echo "stage: hil-fault-matrix FAIL (no result line) in ${total_s}s"
  exit 1
fi
echo "$result"
if [[ "$result" =~ fail=0\  ]] && ! [[ "$result" =~ pass=0\  ]]; then
  echo "stage: hil-fault-matrix ok ($result) in ${total_s}s"
  exit 0
fi
echo "stage: hil-fault-matrix FAIL ($result) in ${total_s}s"
exit 1
