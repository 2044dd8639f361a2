// Cost of one plant advance() (one 1 ms control period) with the default boom on
// the default truck, under a PD hold that keeps the boom moving about a pose:
// RK4 at the automatic substep count (1), 4 substeps, and Dormand-Prince 5(4);
// plus the locked boom (kHold).
#include <benchmark/benchmark.h>

#include "plant_test_util.hpp"

namespace boomrt::test {
namespace {

void run(benchmark::State& state, const sim::PlantConfig& config, can::CommandMode mode) {
  const Model<double, 5> boom = boom_model();
  Plant5 plant;
  if (plant.configure(boom, truck_model(), {}, config) != sim::PlantStatus::kOk) {
    state.SkipWithError("configure failed");
    return;
  }
  const Q5 q0 = pose(0, 30, 10, 0.3, -20);
  const Q5 target = pose(60, 45, 25, 0.6, -35);
  plant.reset(q0);
  Data<double, 5> data;
  const Q5 g_ff = gravity_torques(boom, data, target);
  const Q5 kp(2.0e4, 6.0e4, 3.0e4, 3.0e3, 2.0e3);
  const Q5 kd(2.0e3, 4.0e3, 2.0e3, 3.0e2, 1.0e2);
  for (auto _ : state) {
    const sim::PlantSample<5>& s = plant.sample();
    const Q5 effort = g_ff + kp.cwiseProduct(target - s.q) - kd.cwiseProduct(s.qd);
    benchmark::DoNotOptimize(plant.advance(effort, mode));
    if (plant.sample().t_s > 4.0) plant.reset(q0);
  }
  state.counters["substeps"] = plant.substeps();
  state.counters["dp_steps_per_period"] =
      benchmark::Counter(static_cast<double>(plant.counters().dp_accepted + plant.counters().dp_rejected) /
                         static_cast<double>(plant.counters().periods + 1));
}

void BM_plant_rk4_auto(benchmark::State& s) { run(s, fixed_step(), can::CommandMode::kEffort); }
void BM_plant_rk4_4substeps(benchmark::State& s) { run(s, fixed_step(4), can::CommandMode::kEffort); }
void BM_plant_dormand_prince(benchmark::State& s) { run(s, dormand_prince(), can::CommandMode::kEffort); }
void BM_plant_rk4_hold(benchmark::State& s) { run(s, fixed_step(), can::CommandMode::kHold); }
BENCHMARK(BM_plant_rk4_auto);
BENCHMARK(BM_plant_rk4_4substeps);
BENCHMARK(BM_plant_dormand_prince);
BENCHMARK(BM_plant_rk4_hold);

}  // namespace
}  // namespace boomrt::test

BENCHMARK_MAIN();
