#!/usr/bin/env bash
# Benchmarks boomrt against KDL in one run and counts instructions per call with
# callgrind (stable on a noisy machine). Prints a table: median wall time of 5
# repetitions, the ratio to KDL's RNE measured in the same run, instructions per call;
# then the ECU tick's instruction count for three input sets (executive alone, and the
# whole EcuNode tick: frames in, one tick, frames out), which must agree within 1 %.
# usage: scripts/bench.sh [BENCHMARK_FILTER_REGEX]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
scripts/install-deps.sh host >&2
[ -f build/release/CMakeCache.txt ] || cmake --preset release >/dev/null
cmake --build --preset release --target boomrt-bench boomrt-callcount -j "$(nproc)" >/dev/null
filter="${1:-BM_(boomrt_rnea|boomrt_mass_matrix|boomrt_forward_dynamics|kdl_rnea|boomrt_tick|boomrt_ecu_node_tick)$}"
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
for f in rnea mass_matrix forward_dynamics kdl_rnea tick_a tick_b tick_c ecu_node_a ecu_node_b ecu_node_c; do
  ins[$f]=$(calls "$f")
done

python3 - "$json" "${ins[rnea]}" "${ins[mass_matrix]}" "${ins[forward_dynamics]}" "${ins[kdl_rnea]}" \
  "${ins[tick_a]}" "${ins[ecu_node_a]}" "${ins[tick_a]},${ins[tick_b]},${ins[tick_c]}" \
  "${ins[ecu_node_a]},${ins[ecu_node_b]},${ins[ecu_node_c]}" <<'PY'
import json, sys
data = json.load(open(sys.argv[1]))
ins = dict(zip(["BM_boomrt_rnea", "BM_boomrt_mass_matrix", "BM_boomrt_forward_dynamics", "BM_kdl_rnea",
                "BM_boomrt_tick", "BM_boomrt_ecu_node_tick"], sys.argv[2:8]))
med = {b["run_name"]: b["real_time"] for b in data["benchmarks"] if b.get("aggregate_name") == "median"}
kdl = med.get("BM_kdl_rnea")
print("| benchmark | median [ns] | KDL RNE / this | instructions per call (callgrind) |")
print("|---|---:|---:|---:|")
for name, t in med.items():
    ratio = f"{kdl / t:.1f}x" if kdl else "n/a"
    print(f"| {name} | {t:.0f} | {ratio} | {ins.get(name, '')} |")
for label, counts in (("executive tick", sys.argv[8]), ("EcuNode tick", sys.argv[9])):
    c = [int(x) for x in counts.split(",")]
    spread = 100.0 * (max(c) - min(c)) / min(c)
    verdict = "within 1 %" if spread <= 1.0 else "NOT within 1 %"
    print(f"\n{label}: {' / '.join(str(x) for x in c)} instructions for three input sets ({spread:.2f} % apart, {verdict})")
ctx = data["context"]
print(f"\n{ctx.get('num_cpus')} CPUs at {ctx.get('mhz_per_cpu')} MHz, {ctx.get('date')}")
PY
