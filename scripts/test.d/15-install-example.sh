#!/usr/bin/env bash
# The host release build installed into a temporary prefix, and the example project
# (examples/) built against it as an integrator would: find_package(boomrt) from the
# prefix and from the build tree, the installed machine file, sane numbers out; the
# installed tools find their machine file in the prefix. Uses stage 10's build as it
# is: installs it, rebuilds nothing of boomrt.
set -euo pipefail
cd "$BOOMRT_ROOT"
build=build/release
if [ ! -f "$build/cmake_install.cmake" ] || [ ! -x "$build/cli/boomrt" ]; then
  echo "stage: install-example FAILED: no release build in $build (stage 10-host-build makes it)"
  exit 1
fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"

cmake --install "$build" --prefix "$prefix" >"$work/install.log"
for f in bin/boomrt bin/boomrt-ecu bin/boomrt-loopbench bin/boomrt-cpu-gaps \
         share/boomrt/config/f450_boom.toml share/boomrt/config/paper_4joint.toml share/boomrt/config/boomrt.dbc \
         include/boomrt/version.hpp include/boomrt/dynamics/rnea.hpp include/boomrt/machine_file/machine_config.hpp; do
  [ -e "$prefix/$f" ] || { echo "not installed: $f"; exit 1; }
done
ls "$prefix"/lib*/cmake/boomrt/boomrtConfig.cmake "$prefix"/lib*/cmake/boomrt/boomrtConfigVersion.cmake >/dev/null

# The installed tools: their version, and their default machine file from the prefix.
"$prefix/bin/boomrt" --version
"$prefix/bin/boomrt" dynamics --q 0,0.3,0,0,0 --json >"$work/dynamics.json"
grep -q "\"config\": *\"$prefix/bin/../share/boomrt/config/f450_boom.toml\"" "$work/dynamics.json" \
  || { echo "installed boomrt did not read the prefix's machine file:"; head -c 300 "$work/dynamics.json"; exit 1; }

check_report() {  # check_report REPORT_FILE: finite numbers, wheel loads carrying the weight
  awk '
    $1 != "machine" && $1 != "tip_over" {
      for (i = 2; i <= NF; ++i) if ($i !~ /^-?[0-9]+(\.[0-9]+)?$/) { print "not a finite number: " $0; bad = 1 }
    }
    $1 == "wheel_loads_N" { for (i = 2; i <= 5; ++i) if ($i <= 0) { print "wheel off the ground: " $0; bad = 1 } }
    $1 == "wheel_load_sum_N" { sum = $2 }
    $1 == "weight_N" { weight = $2 }
    END {
      if (weight <= 0) { print "no weight in the report"; exit 1 }
      rel = (sum - weight) / weight; if (rel < 0) rel = -rel
      if (rel > 1e-3) { printf "wheel loads %.1f N do not carry the weight %.1f N\n", sum, weight; exit 1 }
      exit bad
    }' "$1"
}

# The example against the install prefix, then against the build tree's package.
for source in "prefix:-DCMAKE_PREFIX_PATH=$prefix" "build tree:-Dboomrt_DIR=$PWD/$build"; do
  name="${source%%:*}"
  dir="$work/example-$(echo "$name" | tr ' ' _)"
  cmake -S examples -B "$dir" -DCMAKE_BUILD_TYPE=Release "${source#*:}" >"$dir.configure.log" \
    || { cat "$dir.configure.log"; exit 1; }
  cmake --build "$dir" -j "$BOOMRT_JOBS" >"$dir.build.log" || { cat "$dir.build.log"; exit 1; }
  "$dir/boom_report" "$prefix/share/boomrt/config/f450_boom.toml" >"$dir.report"
  cat "$dir.report"
  check_report "$dir.report"
done
# A missing machine file is a clear error, exit 2.
if "$work/example-prefix/boom_report" "$work/none.toml" 2>"$work/err"; then echo "missing file accepted"; exit 1; fi
grep -q "none.toml" "$work/err"

echo "stage: installed to a prefix; examples built against it and the build tree; report sane"
