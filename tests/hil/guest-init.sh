#!/bin/sh
# /init of the HIL guest: mounts the pseudo file systems, loads the CAN modules
# (in dependency order), creates vcan0, runs boomrt-hil and powers off. Every
# outcome ends in one BOOMRT_HIL_RESULT line on the console, which the host reads.
/bin/busybox --install -s /bin
export PATH=/bin:/usr/bin
mount -t proc proc /proc
mount -t sysfs sysfs /sys
mount -t devtmpfs devtmpfs /dev 2>/dev/null
mkdir -p /tmp && mount -t tmpfs tmpfs /tmp
ip link set lo up
fail() {
  echo "BOOMRT_HIL_RESULT pass=0 fail=1 total=1 setup_error=$1"
  poweroff -f
}
for m in can can-raw can-dev vcan; do
  insmod "/lib/modules/$m.ko" || fail "insmod_$m"
done
ip link add dev vcan0 type vcan || fail vcan_create
ip link set vcan0 up || fail vcan_up
echo "BOOMRT_HIL guest: $(uname -r), vcan0 up"
filter="$(sed -n 's/.*boomrt_hil_only=\([^ ]*\).*/\1/p' /proc/cmdline)"
/hil/boomrt-hil $filter
echo "BOOMRT_HIL guest: boomrt-hil exit $?"
poweroff -f
