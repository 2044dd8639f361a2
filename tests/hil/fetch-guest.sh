#!/usr/bin/env bash
# Fetches and unpacks the guest's Debian arm64 packages for the HIL VM, cached
# outside the source tree: the arm64 kernel (version resolved now, from
# linux-image-arm64:arm64), busybox-static, can-utils and libc6.
# Nothing is installed on the host; packages are `apt-get download`ed and
# unpacked with `dpkg-deb -x`. A run with everything cached needs no network.
# usage: tests/hil/fetch-guest.sh        prints the guest directory on its last line
# env:   BOOMRT_CACHE (default ~/.cache/boomrt)
set -euo pipefail
cache="${BOOMRT_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/boomrt}/hil"
debs="$cache/debs"
mkdir -p "$debs"
log() { echo "fetch-guest: $*" >&2; }
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)

# apt's lock is shared with anything else installing on this machine: retry a while.
apt_retry() {
  local i
  for i in $(seq 1 30); do
    if "$@"; then return 0; fi
    log "apt busy or failed (attempt $i): $*"; sleep 5
  done
  return 1
}

ensure_arm64_arch() {
  if ! dpkg --print-foreign-architectures | grep -qx arm64; then
    log "adding dpkg architecture arm64"
    "${sudo_cmd[@]}" dpkg --add-architecture arm64
    apt_retry "${sudo_cmd[@]}" apt-get update -q >/dev/null
  fi
}

# The kernel package linux-image-arm64:arm64 depends on today (empty if apt has no arm64 lists).
resolve_kernel() {
  apt-cache depends linux-image-arm64:arm64 2>/dev/null |
    awk '/Depends: linux-image-[0-9]/ {sub(":arm64", "", $2); print $2; exit}'
}

# Newest cached deb for a package name (offline fallback).
cached_deb() { ls -1 "$debs/$1"_*_arm64.deb 2>/dev/null | sort -V | tail -n 1; }

# Downloads pkg:arm64 at apt's candidate version unless that exact deb is cached.
# apt-cache is slow on a multiarch host (seconds per call): one policy call for all.
candidate() { awk -v p="$1:arm64:" '$1 == p {f = 1; next} f && /Candidate:/ {print $2; exit}' <<<"$policy"; }
fetch() {
  local pkg="$1" version file
  version="$(candidate "$pkg")"
  if [ -z "$version" ] || [ "$version" = "(none)" ]; then
    file="$(cached_deb "$pkg")"
    [ -n "$file" ] || { log "cannot resolve $pkg:arm64 and nothing cached"; return 1; }
    log "$pkg: apt has no candidate, using cached $(basename "$file")"
    echo "$file"; return 0
  fi
  # apt-get download keeps an epoch URL-encoded in the file name ("1:1.35" -> "1%3a1.35").
  file="$debs/${pkg}_${version//:/%3a}_arm64.deb"
  if [ ! -s "$file" ]; then
    log "downloading $pkg:arm64 $version"
    (cd "$debs" && apt_retry apt-get download -q "$pkg:arm64=$version" >/dev/null 2>&1)
  fi
  [ -s "$file" ] || { log "download of $pkg:arm64 $version failed"; return 1; }
  echo "$file"
}

unpack() {  # deb -> cached extraction dir (once per deb)
  local deb="$1" dir
  dir="$cache/root/$(basename "$deb" .deb)"
  if [ ! -f "$dir/.unpacked" ]; then
    rm -rf "$dir"; mkdir -p "$dir"
    dpkg-deb -x "$deb" "$dir"
    touch "$dir/.unpacked"
  fi
  echo "$dir"
}

ensure_arm64_arch || true
kernel_pkg="$(resolve_kernel)"
if [ -z "$kernel_pkg" ]; then
  apt_retry "${sudo_cmd[@]}" apt-get update -q >/dev/null || true
  kernel_pkg="$(resolve_kernel)"
fi
if [ -z "$kernel_pkg" ]; then
  kdeb="$(ls -1 "$debs"/linux-image-[0-9]*_arm64.deb 2>/dev/null | sort -V | tail -n 1)"
  [ -n "$kdeb" ] || { log "cannot resolve the arm64 kernel package and none is cached"; exit 1; }
  kernel_pkg="$(basename "$kdeb" | cut -d_ -f1)"
  log "offline: using cached $kernel_pkg"
fi
policy="$(apt-cache policy "$kernel_pkg:arm64" busybox-static:arm64 can-utils:arm64 libc6:arm64 2>/dev/null || true)"
log "kernel package: $kernel_pkg"

# A failure inside $(...) does not stop the script by itself: check each step.
fetch_unpack() {
  local deb dir
  deb="$(fetch "$1")" || { log "FAILED: $1"; exit 1; }
  dir="$(unpack "$deb")" || { log "FAILED to unpack $deb"; exit 1; }
  echo "$dir"
}
kernel_dir="$(fetch_unpack "$kernel_pkg")" || exit 1
busybox_dir="$(fetch_unpack busybox-static)" || exit 1
canutils_dir="$(fetch_unpack can-utils)" || exit 1
libc_dir="$(fetch_unpack libc6)" || exit 1

kver="${kernel_pkg#linux-image-}"
guest="$cache/guest-$kver"
mkdir -p "$guest"
cat >"$guest/paths.env" <<ENV
KERNEL_VERSION=$kver
KERNEL_DIR=$kernel_dir
BUSYBOX_DIR=$busybox_dir
CANUTILS_DIR=$canutils_dir
LIBC_DIR=$libc_dir
ENV
log "guest inputs ready in $guest"
echo "$guest"
