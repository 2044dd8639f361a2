// One tick of the ECU executive (estimator, fault machine, RNE wrench, truck step
// and stability, envelope with two quasi-static solves, reference, control law,
// saturation) on the default 5-joint boom, in RUN with a moving boom.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <memory>

#include "boom_bench_states.hpp"
#include "boomrt/ecu/executive.hpp"
#include "ecu_node_bench.hpp"
#include "ecu_node_paths.hpp"
#include "shipped_machines.hpp"

namespace boomrt::bench {
namespace {

void BM_boomrt_tick(benchmark::State& state) {
  const BoomBench& b = boom_bench();
  const config::MachineConfig<5> cfg = test::default_machine();
  truck::TruckModel<double> tm;
  truck::TruckField field;
  truck::build_truck(cfg.truck, tm, &field);
  const ecu::ExecutiveConfig<double, 5> ecfg = ecu::executive_config_for(b.model, cfg.control.kp, cfg.control.kd);
  ecu::Executive<double, 5> exec;
  exec.configure(b.model, tm, ecfg);
  ecu::TickInput<double, 5> in;
  ecu::TickOutput<double, 5> out;
  std::uint64_t k = 0;
  for (auto _ : state) {
    const double t = 1e-3 * static_cast<double>(k);
    for (int i = 0; i < 5; ++i) in.q_measured[i] = 0.5 + 0.1 * std::sin(t + i);
    in.fresh = control::all_joints<5>();
    in.now_us = k * 1000U;
    if (exec.step(in, out) != ecu::ExecutiveStatus::kOk) {
      state.SkipWithError("executive not configured");
      break;
    }
    benchmark::DoNotOptimize(out.command.effort);
    ++k;
  }
}
BENCHMARK(BM_boomrt_tick);

// The ECU's whole tick as boomrt-ecu and boomrt-loopbench run it: the 3 joint-position
// frames in (decode, CRC-8, alive counter) -> the executive's tick -> the joint
// commands encoded, plus the rate-divided telemetry (100 Hz, 10 Hz).
void BM_boomrt_ecu_node_tick(benchmark::State& state) {
  const auto bench = std::make_unique<EcuNodeBench>(1);
  std::uint64_t k = 0;
  for (; k < 100; ++k) bench->tick(k);  // INIT -> RUN
  for (auto _ : state) {
    bench->tick(k++);
    benchmark::DoNotOptimize(bench->tx().frames[0]);
  }
}
BENCHMARK(BM_boomrt_ecu_node_tick);

// The costliest of the EcuNode tick's paths (boomrt-callcount's path table,
// docs/runtime.md): one share of a replan's search, on a new set point mid-move.
// Each iteration runs that one tick on a fresh copy of the node as it was before it;
// the copy is outside the time (manual time: the tick's own clock readings).
constexpr const char* kWorstPath = "replan";
constexpr int kWorstOccurrence = 1;

void run_path_tick(benchmark::State& state, const char* path, int occurrence) {
  const PathScenario* found = find_path(path);
  if (found == nullptr) {
    state.SkipWithError("no such path");
    return;
  }
  PathScenario s = *found;
  if (occurrence > 0) s.occurrence = occurrence;
  std::uint64_t tick = 0;
  const auto before = bench_before_path(s, tick);
  if (!before) {
    state.SkipWithError("path not taken");
    return;
  }
  auto work = std::make_unique<EcuNodePathBench>(*before);
  for (auto _ : state) {
    *work = *before;  // outside the manual time, which is the tick's alone
    const auto start = std::chrono::steady_clock::now();
    work->tick(tick);
    const auto end = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(work->tx().frames[0]);
    state.SetIterationTime(std::chrono::duration<double>(end - start).count());
  }
}

void BM_boomrt_ecu_node_tick_worst(benchmark::State& state) { run_path_tick(state, kWorstPath, kWorstOccurrence); }
BENCHMARK(BM_boomrt_ecu_node_tick_worst)->UseManualTime();

// The steady path through the same harness (a fresh copy each iteration): the copy
// leaves the node's data laid out anew in the cache, which costs the tick time; this
// is the like-for-like reference for the worst tick's time.
void BM_boomrt_ecu_node_tick_steady_on_copy(benchmark::State& state) { run_path_tick(state, "steady", 0); }
BENCHMARK(BM_boomrt_ecu_node_tick_steady_on_copy)->UseManualTime();

// A tip move's costliest ticks through the same harness: of its search (one step(1)
// of the shape search on a tick without costlier paths) and of its path check (the
// last unit: two samples, the path taken, TipStatus sent). The occurrences are the
// costliest in instructions (scripts/bench.sh's path table prints them).
constexpr int kTipSearchWorstOccurrence = 27;
constexpr int kTipPlanWorstOccurrence = 12;

void BM_boomrt_ecu_node_tick_tip_search(benchmark::State& state) {
  run_path_tick(state, "tip_search", kTipSearchWorstOccurrence);
}
BENCHMARK(BM_boomrt_ecu_node_tick_tip_search)->UseManualTime();

void BM_boomrt_ecu_node_tick_tip_plan(benchmark::State& state) {
  run_path_tick(state, "tip_plan", kTipPlanWorstOccurrence);
}
BENCHMARK(BM_boomrt_ecu_node_tick_tip_plan)->UseManualTime();

}  // namespace
}  // namespace boomrt::bench
