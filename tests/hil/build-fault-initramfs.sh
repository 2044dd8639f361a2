#!/usr/bin/env bash
# Builds the fault-matrix guest's initramfs: what build-initramfs.sh packs for the
# vcan suite (busybox, the CAN modules, can-utils and libc) plus the two programs of
# the fault matrix, dynamically linked as the aarch64 cross build makes them:
# `boomrt` (the plant: boomrt sim --can) and `boomrt-ecu`, the shared libraries
# they need (libstdc++, libgcc_s, libm from the toolchain and libc6; toml++ from
# Debian's libtomlplusplus3:arm64, which ships no static library), the machine file,
# the case scenarios, the static fm-act harness tool and the guest script as /init.
# The machine file is fault-matrix/guest-machine-file.sh's for RATE (default 1000):
# config/f450_boom.toml with the control law, estimator and fault windows the
# guest's rate needs.
# usage: tests/hil/build-fault-initramfs.sh GUEST_DIR BOOMRT_BIN BOOMRT_ECU_BIN FM_ACT_BIN OUT_INITRD
#                                           [RATE_HZ]
set -euo pipefail
guest="$1"; sim_bin="$2"; ecu_bin="$3"; act_bin="$4"; out="$5"; rate="${6:-1000}"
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
"$here/fault-matrix/guest-machine-file.sh" "$rate" >"$stage/fm/f450_boom.toml"
grep -E '^(law|ct_natural_frequency|kp|kd|bandwidth|overrun_window|input_max_age|stale_after|lost_after) = ' "$stage/fm/f450_boom.toml" >&2
cp "$here"/fault-matrix/cases/*.toml "$stage/fm/cases/"
cp "$here/fault-matrix/judge-case.awk" "$stage/fm/"
cp "$here/fault-matrix/guest-fault-matrix.sh" "$stage/init"
chmod +x "$stage/init" "$stage/bin/busybox" "$stage/fm/boomrt" "$stage/fm/boomrt-ecu" "$stage/fm/fm-act"
(cd "$stage" && find . -mindepth 1 | LC_ALL=C sort | cpio -o -H newc --quiet --owner=0:0) | gzip -1 >"$out.tmp"
mv "$out.tmp" "$out"
echo "build-fault-initramfs: $out ($(du -k "$out" | cut -f1) KiB)" >&2
