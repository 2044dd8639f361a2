#!/usr/bin/env bash
# Benchmarks boomrt against KDL in one run and counts instructions per call with
# callgrind (stable on a noisy machine). Prints a table: median wall time of 5
# repetitions, the ratio to KDL's RNE measured in the same run, instructions per call.
# usage: scripts/bench.sh [BENCHMARK_FILTER_REGEX]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
scripts/install-deps.sh host >&2
[ -f build/release/CMakeCache.txt ] || cmake --preset release >/dev/null
cmake --build --preset release --target boomrt-bench boomrt-callcount -j "$(nproc)" >/dev/null
filter="${1:-BM_(boomrt_rnea|boomrt_mass_matrix|boomrt_forward_dynamics|kdl_rnea)$}"
json="$(mktemp)"
trap 'rm -f "$json"' EXIT
build/release/tests/bench/boomrt-bench --benchmark_filter="$filter" --benchmark_repetitions=5 \
  --benchmark_report_aggregates_only=true --benchmark_format=json >"$json" 2>/dev/null

# Instructions per call: the difference of two callgrind runs over K1 and K2 calls.
calls() {
  local name="$1" a b
  a=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null build/release/tests/bench/boomrt-callcount "$name" 2000 2>&1 | sed -n 's/.*Collected : \([0-9]*\).*/\1/p')
  b=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null build/release/tests/bench/boomrt-callcount "$name" 12000 2>&1 | sed -n 's/.*Collected : \([0-9]*\).*/\1/p')
  echo $(( (b - a) / 10000 ))
}
declare -A ins
for f in rnea mass_matrix forward_dynamics kdl_rnea; do ins[$f]=$(calls "$f"); done

python3 - "$json" "${ins[rnea]}" "${ins[mass_matrix]}" "${ins[forward_dynamics]}" "${ins[kdl_rnea]}" <<'PY'
import json, sys
data = json.load(open(sys.argv[1]))
ins = dict(zip(["BM_boomrt_rnea", "BM_boomrt_mass_matrix", "BM_boomrt_forward_dynamics", "BM_kdl_rnea"], sys.argv[2:6]))
med = {b["run_name"]: b["real_time"] for b in data["benchmarks"] if b.get("aggregate_name") == "median"}
kdl = med.get("BM_kdl_rnea")
print("| benchmark | median [ns] | KDL RNE / this | instructions per call (callgrind) |")
print("|---|---:|---:|---:|")
for name, t in med.items():
    ratio = f"{kdl / t:.1f}x" if kdl else "n/a"
    print(f"| {name} | {t:.0f} | {ratio} | {ins.get(name, '')} |")
ctx = data["context"]
print(f"\n{ctx.get('num_cpus')} CPUs at {ctx.get('mhz_per_cpu')} MHz, {ctx.get('date')}")
PY
