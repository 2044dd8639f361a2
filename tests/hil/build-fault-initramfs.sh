#!/usr/bin/env bash
# Builds the fault-matrix guest's initramfs: what build-initramfs.sh packs for the
# vcan suite (busybox, the CAN modules, can-utils and libc) plus the two programs of
# the fault matrix, dynamically linked as the aarch64 cross build makes them:
# `boomrt` (the plant: boomrt sim --can) and `boomrt-ecu`, the shared libraries
# they need (libstdc++, libgcc_s, libm from the toolchain and libc6; toml++ from
# Debian's libtomlplusplus3:arm64, which ships no static library), the machine file,
# the case scenarios, the static fm-act harness tool and the guest script as /init.
# The machine file is config/f450_boom.toml with the [control] kp and kd scaled by
# GAIN_SCALE (default 1): the paper's gains are tuned for 1 kHz, and the PD loop of
# the light joints (bucket, upper boom) goes unstable at a few hundred Hz, the rate
# an emulated guest can keep; run-fault-matrix.sh passes rate / 1000. The estimator's
# [control.estimator] bandwidth scales the same way: the file's 50 Hz at 1 kHz is
# w0 T = 0.31; at 100 Hz it would be w0 T = pi, near-deadbeat gains that turn the
# guest's sample-timing jitter into velocity noise and refused "jumps" (a HOLD in
# mid-move, 126 samples refused, in one run).
# OVERRUN_WINDOW (default: the file's) replaces [control.fault] overrun_window_ticks:
# the window is meant as a time (1000 ticks = 1 s at 1 kHz), and at 100 Hz 1000 ticks
# would gather an emulator's scheduling hiccups over 10 s into a "burst".
# [control.fault] input_max_age_ticks becomes 2: the plant and the ECU free-run at
# the same rate in two processes, and when their periods fall in phase the ECU's
# ticks see 0 and 2 position frames alternately (INIT then never counted
# init_valid_ticks valid ticks in a row).
# usage: tests/hil/build-fault-initramfs.sh GUEST_DIR BOOMRT_BIN BOOMRT_ECU_BIN FM_ACT_BIN OUT_INITRD
#                                           [GAIN_SCALE [OVERRUN_WINDOW]]
set -euo pipefail
guest="$1"; sim_bin="$2"; ecu_bin="$3"; act_bin="$4"; out="$5"; gain_scale="${6:-1}"; window="${7:-}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
# shellcheck disable=SC1091
. "$guest/paths.env"
stage="$(mktemp -d "${TMPDIR:-/tmp}/boomrt-fm-initramfs.XXXXXX")"
trap 'rm -rf "$stage"' EXIT
mkdir -p "$stage"/{bin,usr/bin,lib/modules,lib/aarch64-linux-gnu,fm/cases,proc,sys,dev,tmp}

cp "$BUSYBOX_DIR/bin/busybox" "$stage/bin/busybox"
ln -s busybox "$stage/bin/sh"
mods="$KERNEL_DIR/lib/modules/$KERNEL_VERSION/kernel"
for rel in net/can/can net/can/can-raw drivers/net/can/dev/can-dev drivers/net/can/vcan; do
  name="$(basename "$rel")"
  if [ -f "$mods/$rel.ko" ]; then cp "$mods/$rel.ko" "$stage/lib/modules/$name.ko"
  elif [ -f "$mods/$rel.ko.xz" ]; then xz -dc "$mods/$rel.ko.xz" >"$stage/lib/modules/$name.ko"
  elif [ -f "$mods/$rel.ko.zst" ]; then zstd -qdc "$mods/$rel.ko.zst" >"$stage/lib/modules/$name.ko"
  elif [ -f "$mods/$rel.ko.gz" ]; then gzip -dc "$mods/$rel.ko.gz" >"$stage/lib/modules/$name.ko"
  else echo "build-fault-initramfs: module $rel not found in $mods" >&2; exit 1
  fi
done
for tool in candump cansend cangen; do cp "$CANUTILS_DIR/usr/bin/$tool" "$stage/usr/bin/"; done
cp "$LIBC_DIR/lib/ld-linux-aarch64.so.1" "$stage/lib/"
for lib in libc.so.6 libm.so.6; do cp "$LIBC_DIR/lib/aarch64-linux-gnu/$lib" "$stage/lib/aarch64-linux-gnu/"; done
for lib in libstdc++.so.6 libgcc_s.so.1; do
  cp -L "$(aarch64-linux-gnu-g++ -print-file-name="$lib")" "$stage/lib/aarch64-linux-gnu/"
done
toml=/usr/lib/aarch64-linux-gnu/libtomlplusplus.so.3
[ -f "$toml" ] || { echo "build-fault-initramfs: $toml missing (apt-get install libtomlplusplus-dev:arm64)" >&2; exit 1; }
cp -L "$toml" "$stage/lib/aarch64-linux-gnu/"
# Every library the programs name must be in the image: a missing one would only show
# as a cryptic loader error on the guest's console.
for bin in "$sim_bin" "$ecu_bin"; do
  for need in $(aarch64-linux-gnu-readelf -d "$bin" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p'); do
    [ -f "$stage/lib/aarch64-linux-gnu/$need" ] ||
      { echo "build-fault-initramfs: $(basename "$bin") needs $need, not packed" >&2; exit 1; }
  done
done

cp "$sim_bin" "$stage/fm/boomrt"
cp "$ecu_bin" "$stage/fm/boomrt-ecu"
cp "$act_bin" "$stage/fm/fm-act"
awk -v k="$gain_scale" -v w="$window" '
  /^(kp|kd|bandwidth) = \[/ {
    line = $0; sub(/\].*/, "", line); head = line; sub(/\[.*/, "", head); sub(/^[^[]*\[/, "", line)
    n = split(line, v, ","); out = head "["
    for (i = 1; i <= n; ++i) out = out (i > 1 ? ", " : "") sprintf("%.1f", v[i] * k)
    print out "]  # config/f450_boom.toml x " k " (tests/hil/build-fault-initramfs.sh)"; next
  }
  /^input_max_age_ticks *=/ {
    print "input_max_age_ticks = 2  # plant and ECU free-run at one rate (tests/hil/build-fault-initramfs.sh)"; next
  }
  w != "" && /^overrun_window_ticks *=/ {
    print "overrun_window_ticks = " w "  # the HIL rate'"'"'s 1 s (tests/hil/build-fault-initramfs.sh)"; next
  }
  { print }' "$root/config/f450_boom.toml" >"$stage/fm/f450_boom.toml"
grep -E '^(kp|kd|bandwidth|overrun_window_ticks|input_max_age_ticks) = ' "$stage/fm/f450_boom.toml" >&2
cp "$here"/fault-matrix/cases/*.toml "$stage/fm/cases/"
cp "$here/fault-matrix/judge-case.awk" "$stage/fm/"
cp "$here/fault-matrix/guest-fault-matrix.sh" "$stage/init"
chmod +x "$stage/init" "$stage/bin/busybox" "$stage/fm/boomrt" "$stage/fm/boomrt-ecu" "$stage/fm/fm-act"
(cd "$stage" && find . -mindepth 1 | LC_ALL=C sort | cpio -o -H newc --quiet --owner=0:0) | gzip -1 >"$out.tmp"
mv "$out.tmp" "$out"
echo "build-fault-initramfs: $out ($(du -k "$out" | cut -f1) KiB)" >&2
