#!/usr/bin/env bash
# Benchmarks boomrt against KDL in one run and counts instructions per call with
# callgrind (stable on a noisy machine). Prints a table: median wall time of 5
# repetitions, the ratio to KDL's RNE measured in the same run, instructions per call;
# then the ECU tick's instruction count for three input sets (executive alone, and the
# whole EcuNode tick: frames in, one tick, frames out), which must agree within 1 %;
# then the EcuNode tick's paths (tests/bench/ecu_node_paths.hpp): the instructions of
# one tick taking each (of a replan's and a tip move's phases, the costliest of their
# ticks), the worst marked, and its ratio to the steady tick; and the costliest single
# step(1) of the tip-shape search.
# usage: scripts/bench.sh [BENCHMARK_FILTER_REGEX]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
scripts/install-deps.sh host >&2
[ -f build/release/CMakeCache.txt ] || cmake --preset release >/dev/null
cmake --build --preset release --target boomrt-bench boomrt-callcount -j "$(nproc)" >/dev/null
filter="${1:-BM_(boomrt_rnea|boomrt_mass_matrix|boomrt_forward_dynamics|kdl_rnea|boomrt_tick|boomrt_ecu_node_tick|boomrt_ecu_node_tick_worst|boomrt_ecu_node_tick_steady_on_copy|boomrt_ecu_node_tick_tip_search|boomrt_ecu_node_tick_tip_plan)(/manual_time)?$}"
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
# Instructions of the one tick a path entry passes through measured_tick (bound at
# start-up, LD_BIND_NOW, so no lazy symbol lookup lands in it); 0 if not taken.
path_tick() {
  LD_BIND_NOW=1 valgrind --tool=callgrind --callgrind-out-file=/dev/null --toggle-collect='*measured_tick*' \
    build/release/tests/bench/boomrt-callcount "path:$1" "$2" </dev/null 2>&1 | sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}
# The costliest single step(1) of the tip-shape search: every step of 8 searches
# passes through measured_tip_step, and callgrind dumps each one (--dump-after takes
# the function's full name); the largest dump is the worst step.
tip_step_worst() {
  local dir
  dir="$(mktemp -d)"
  LD_BIND_NOW=1 valgrind --tool=callgrind --callgrind-out-file="$dir/cg.out" --toggle-collect='*measured_tip_step*' \
    --dump-after='(anonymous namespace)::measured_tip_step(boomrt::truck::StableTipShape<double, 5, 49>&)' \
    build/release/tests/bench/boomrt-callcount tip_shape_step_worst 8 >/dev/null 2>&1
  cat "$dir"/cg.out.* | sed -n 's/^summary: *\([0-9]*\).*/\1/p' | sort -n | tail -1
  rm -rf "$dir"
}
# A path taken on many ticks (a replan's search, a tip move's phases): every tick
# that takes it passes through measured_tick, callgrind dumps each (--dump-after);
# prints the costliest dump's instructions, its occurrence (1-based, for path:NAME K)
# and the number of ticks.
path_worst() {
  local dir
  dir="$(mktemp -d)"
  LD_BIND_NOW=1 valgrind --tool=callgrind --callgrind-out-file="$dir/cg.out" --toggle-collect='*measured_tick*' \
    --dump-after='(anonymous namespace)::measured_tick(boomrt::bench::EcuNodePathBench&, unsigned long)' \
    build/release/tests/bench/boomrt-callcount "path_each:$1" 0 >/dev/null 2>&1
  for f in $(ls -v "$dir"/cg.out.*); do sed -n 's/^summary: *\([0-9]*\).*/\1/p' "$f"; done |
    awk '$1 > w { w = $1; at = NR } END { printf "%d %d %d\n", w, at, NR }'
  rm -rf "$dir"
}
paths_table="$(mktemp)"
trap 'rm -f "$json" "$paths_table"' EXIT
while IFS=$'\t' read -r name what; do
  if [ "$name" = replan ] || [ "${name#tip_}" != "$name" ]; then
    # Every tick of the phase: the costliest one counts.
    read -r worst at count < <(path_worst "$name")
    printf '%s\t%s (costliest of %d ticks, occurrence %d)\t%s\n' "$name" "$what" "$count" "$at" "$worst" >>"$paths_table"
  else
    printf '%s\t%s\t%s\n' "$name" "$what" "$(path_tick "$name" 0)" >>"$paths_table"
  fi
done < <(build/release/tests/bench/boomrt-callcount path:list 0)

declare -A ins
for f in rnea mass_matrix forward_dynamics kdl_rnea tick_a tick_b tick_c ecu_node_a ecu_node_b ecu_node_c \
  replan_search_at_once; do
  ins[$f]=$(calls "$f")
done

python3 - "$json" "${ins[rnea]}" "${ins[mass_matrix]}" "${ins[forward_dynamics]}" "${ins[kdl_rnea]}" \
  "${ins[tick_a]}" "${ins[ecu_node_a]}" "${ins[tick_a]},${ins[tick_b]},${ins[tick_c]}" \
  "${ins[ecu_node_a]},${ins[ecu_node_b]},${ins[ecu_node_c]}" "$paths_table" "${ins[replan_search_at_once]}" \
  "$(tip_step_worst)" <<'PY'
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
rows = [l.rstrip("\n").split("\t") for l in open(sys.argv[10]) if l.strip()]
counts = {r[0]: int(r[2]) for r in rows if len(r) > 2 and r[2] and int(r[2]) > 0}
steady = counts.get("steady")
worst = max(counts, key=counts.get) if counts else None
print("\n| EcuNode tick path | what selects it | instructions (callgrind) | / steady |")
print("|---|---|---:|---:|")
for r in rows:
    name, what, n = r[0], r[1], (r[2] if len(r) > 2 else "")
    mark = " **worst**" if name == worst else ""
    ratio = f"{int(n) / steady:.2f}x" if n and steady else "n/a"
    n = n if n and int(n) > 0 else ""
    print(f"| {name}{mark} | {what} | {n or 'not taken'} | {ratio if n else 'n/a'} |")
if worst and steady:
    r = counts[worst] / steady
    print(f"\nworst tick ({worst}) / steady tick: {r:.2f}x ({'within' if r <= 2.0 else 'NOT within'} 2x)")
print(f"a replan's whole search done at once (12 candidates x 5 joints, none found): {sys.argv[11]} instructions")
print(f"the tip-shape search's costliest step(1) (8 targets x 252 steps): {sys.argv[12]} instructions"
      + (f", {int(sys.argv[12]) / steady:.2f}x steady" if steady and sys.argv[12] else ""))
# The worst tick runs on a fresh copy of the node each iteration (manual time):
# compare it with the steady tick through the same harness, and with the plain one.
med = {k.replace("/manual_time", ""): v for k, v in med.items()}
w, sc, st = (med.get(k) for k in ("BM_boomrt_ecu_node_tick_worst", "BM_boomrt_ecu_node_tick_steady_on_copy",
                                  "BM_boomrt_ecu_node_tick"))
if w and sc and st:
    print(f"timed: worst {w:.0f} ns / steady on a copy {sc:.0f} ns = {w / sc:.2f}x "
          f"(steady in place {st:.0f} ns: {w / st:.2f}x)")
for key, label in (("BM_boomrt_ecu_node_tick_tip_search", "search"), ("BM_boomrt_ecu_node_tick_tip_plan", "path-check")):
    tip = med.get(key)
    if tip and sc:
        print(f"timed: a tip move's costliest {label} tick {tip:.0f} ns / steady on a copy {sc:.0f} ns = {tip / sc:.2f}x")
ctx = data["context"]
print(f"\n{ctx.get('num_cpus')} CPUs at {ctx.get('mhz_per_cpu')} MHz, {ctx.get('date')}")
PY
