#!/usr/bin/env bash
# Builds the HIL guest's initramfs: busybox, the can/can-raw/can-dev/vcan modules
# of the fetched kernel (decompressed if Debian ships .ko.xz/.ko.zst), can-utils'
# candump/cansend/cangen with the arm64 libc they link against, and the static
# boomrt-hil program.
# With a 4th argument, also the (dynamically linked) HAL unit-test binary and the
# cross toolchain's libstdc++ and libgcc_s it needs.
# usage: tests/hil/build-initramfs.sh GUEST_DIR BOOMRT_HIL_BINARY OUT_INITRD [HAL_UNIT_BINARY]
set -euo pipefail
guest="$1"; hil_bin="$2"; out="$3"; unit_bin="${4:-}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# shellcheck disable=SC1091
. "$guest/paths.env"
stage="$(mktemp -d "${TMPDIR:-/tmp}/boomrt-initramfs.XXXXXX")"
trap 'rm -rf "$stage"' EXIT
mkdir -p "$stage"/{bin,usr/bin,lib/modules,lib/aarch64-linux-gnu,hil,proc,sys,dev,tmp}

cp "$BUSYBOX_DIR/bin/busybox" "$stage/bin/busybox"
ln -s busybox "$stage/bin/sh"  # /init's interpreter, before busybox --install runs
mods="$KERNEL_DIR/lib/modules/$KERNEL_VERSION/kernel"
for rel in net/can/can net/can/can-raw drivers/net/can/dev/can-dev drivers/net/can/vcan; do
  name="$(basename "$rel")"
  if [ -f "$mods/$rel.ko" ]; then cp "$mods/$rel.ko" "$stage/lib/modules/$name.ko"
  elif [ -f "$mods/$rel.ko.xz" ]; then xz -dc "$mods/$rel.ko.xz" >"$stage/lib/modules/$name.ko"
  elif [ -f "$mods/$rel.ko.zst" ]; then zstd -qdc "$mods/$rel.ko.zst" >"$stage/lib/modules/$name.ko"
  elif [ -f "$mods/$rel.ko.gz" ]; then gzip -dc "$mods/$rel.ko.gz" >"$stage/lib/modules/$name.ko"
  else echo "build-initramfs: module $rel not found in $mods" >&2; exit 1
  fi
done
for tool in candump cansend cangen; do cp "$CANUTILS_DIR/usr/bin/$tool" "$stage/usr/bin/"; done
# can-utils are dynamic: the loader and libc from libc6:arm64.
cp "$LIBC_DIR/lib/ld-linux-aarch64.so.1" "$stage/lib/"
cp "$LIBC_DIR/lib/aarch64-linux-gnu/libc.so.6" "$stage/lib/aarch64-linux-gnu/"
cp "$hil_bin" "$stage/hil/boomrt-hil"
if [ -n "$unit_bin" ] && [ -f "$unit_bin" ]; then
  cp "$unit_bin" "$stage/hil/boomrt-hal-unit"
  cp "$LIBC_DIR/lib/aarch64-linux-gnu/libm.so.6" "$stage/lib/aarch64-linux-gnu/"
  for lib in libstdc++.so.6 libgcc_s.so.1; do
    cp -L "$(aarch64-linux-gnu-g++ -print-file-name="$lib")" "$stage/lib/aarch64-linux-gnu/"
  done
fi
cp "$here/guest-init.sh" "$stage/init"
chmod +x "$stage/init" "$stage/bin/busybox" "$stage/hil/boomrt-hil"
(cd "$stage" && find . -mindepth 1 | LC_ALL=C sort | cpio -o -H newc --quiet --owner=0:0) | gzip -1 >"$out.tmp"
mv "$out.tmp" "$out"
echo "build-initramfs: $out ($(du -k "$out" | cut -f1) KiB)" >&2
