#!/usr/bin/env bash
# Prints the fault matrix's machine file for a loop rate: config/f450_boom.toml with
# input_max_age = one period (plant and ECU free-run at one rate, so a tick sees 0 or
# 2 position samples: a sample one sensor period old still counts as fresh).
# Below 1 kHz the guest is the emulated ECU of a 100 Hz loop under TCG, which stalls
# both programs for tens of ms: its fault times are ten times the truck's (stale after
# 0.1 s, recover 0.05 s, INIT 0.2 s valid / 20 s timeout, HOLD 5 s, estimator lost
# after 0.5 s and re-seeded after 0.05 s), the control law becomes computed torque
# (ct_natural_frequency 4 rad/s) with a 15 Hz estimator: the paper's PD gains are
# tuned for 1 kHz, and at 100 Hz no PD gain set both tracks and stays stable once the
# ECU runs as a loop of its own (the booms' coupled inertia and the extra period of
# delay; README.md here has the measurements). Below 1 kHz the tilt sensor's timeout
# is 0.1 s: the emulated plant's hiccups silence every frame for tens of ms, and the
# tilt sensor must not hold the boom sooner than the joints' own stale time would.
# Every value is in seconds: the executive converts them for the rate it runs at.
# build-fault-initramfs.sh packs it into the guest; the host's two-loop
# lockstep tests (tests/sim) run the same file.
# usage: tests/hil/fault-matrix/guest-machine-file.sh RATE_HZ >FILE
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
rate="${1:?usage: guest-machine-file.sh RATE_HZ}"
awk -v r="$rate" '
  BEGIN { low = r < 1000; note = "  # the fault matrix at " r " Hz (tests/hil/fault-matrix/guest-machine-file.sh)" }
  low && /^law *=/ { print "law = \"computed-torque\"" note; next }
  low && /^ct_natural_frequency *=/ { print "ct_natural_frequency = 4.0" note; next }
  low && /^bandwidth = \[/ {
    n = split($0, v, ","); out = "bandwidth = ["
    for (i = 1; i <= n; ++i) out = out (i > 1 ? ", " : "") "15.0"
    print out "]" note; next
  }
  /^input_max_age *=/ { printf "input_max_age = %.9g%s\n", 1 / r, note; next }
  low && /^startup_timeout *=/ { print "startup_timeout = 20.0" note; next }
  low && /^init_valid_time *=/ { print "init_valid_time = 0.2" note; next }
  low && /^stale_after *=/ { print "stale_after = 0.1" note; next }
  low && /^recover_valid_time *=/ { print "recover_valid_time = 0.05" note; next }
  low && /^hold_max *=/ { print "hold_max = 5.0" note; next }
  low && /^lost_after *=/ { print "lost_after = 0.5" note; next }
  low && /^reacquire_after *=/ { print "reacquire_after = 0.05" note; next }
  /^\[/ { tilt = ($1 == "[sensors.tilt]") }
  low && tilt && /^timeout *=/ { print "timeout = 0.1" note; next }
  { print }' "$here/../../../config/f450_boom.toml"
