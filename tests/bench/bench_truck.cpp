// Truck benchmarks on the default truck: one 1 ms step of the 7-DOF ride model, the
// quasi-static wheel loads (five fixed 3x3 solves), the per-tick stability measures,
// and one step plus stability together (the real-time budget: < 200 ns on x86-64).
// Inputs cycle over a table of boom wrenches so no branch is always predicted.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstddef>

#include "boomrt/truck/truck.hpp"

namespace boomrt::bench {
namespace {

constexpr std::size_t kTruckInputs = 64;

struct TruckBench {
  truck::TruckModel<double> model;
  std::array<truck::TruckInputs<double>, kTruckInputs> inputs{};
  truck::StabilityThresholds<double> thresholds{};
  TruckBench() {
    truck::build_truck(truck::default_truck<double>(), model, nullptr);
    for (std::size_t k = 0; k < kTruckInputs; ++k) {
      const double a = 0.1 * static_cast<double>(k);
      truck::TruckInputs<double>& in = inputs[k];
      in.cg_wrench.force_N = Vec3<double>(500.0 * std::sin(a), 300.0 * std::cos(a), -10.6e3);
      // Up to 1.0x the tip-over moment in roll: some inputs lift a wheel.
      in.cg_wrench.moment_Nm = Vec3<double>(-55e3 * std::sin(0.7 * a), 20e3 * std::cos(a), 0.0);
      in.gravity_mps2 = truck::gravity_in_truck(9.80665, 0.05 * std::sin(a), 0.05 * std::cos(a));
    }
  }
};

const TruckBench& truck_bench() {
  static const TruckBench b;
  return b;
}

void BM_boomrt_truck_step(benchmark::State& state) {
  const TruckBench& b = truck_bench();
  truck::TruckData<double> data;
  std::size_t k = 0;
  for (auto _ : state) {
    // Held inputs for a few steps each, as a 1 kHz loop sees them.
    benchmark::DoNotOptimize(truck::truck_step(b.model, data, b.inputs[(k++ / 8) % kTruckInputs], 1e-3));
    benchmark::DoNotOptimize(data.loads);
  }
}
BENCHMARK(BM_boomrt_truck_step);

void BM_boomrt_quasi_static(benchmark::State& state) {
  const TruckBench& b = truck_bench();
  truck::QuasiStatic<double> out;
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(truck::quasi_static(b.model, b.inputs[k++ % kTruckInputs], out));
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_boomrt_quasi_static);

void BM_boomrt_stability(benchmark::State& state) {
  const TruckBench& b = truck_bench();
  std::array<truck::WheelLoads<double>, kTruckInputs> loads{};
  for (std::size_t k = 0; k < kTruckInputs; ++k) {
    truck::QuasiStatic<double> qs;
    truck::quasi_static(b.model, b.inputs[k], qs);
    loads[k] = qs.loads;
  }
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ % kTruckInputs;
    truck::Stability<double> st = truck::evaluate_stability(
        b.model, loads[i], b.inputs[i].cg_wrench, b.inputs[i].gravity_mps2, b.thresholds);
    benchmark::DoNotOptimize(st);
  }
}
BENCHMARK(BM_boomrt_stability);

void BM_boomrt_truck_step_and_stability(benchmark::State& state) {
  const TruckBench& b = truck_bench();
  truck::TruckData<double> data;
  std::size_t k = 0;
  for (auto _ : state) {
    const truck::TruckInputs<double>& in = b.inputs[(k++ / 8) % kTruckInputs];
    benchmark::DoNotOptimize(truck::truck_step(b.model, data, in, 1e-3));
    truck::Stability<double> st =
        truck::evaluate_stability(b.model, data.loads, in.cg_wrench, in.gravity_mps2, b.thresholds);
    benchmark::DoNotOptimize(st);
  }
}
BENCHMARK(BM_boomrt_truck_step_and_stability);

void BM_boomrt_truck_step_float(benchmark::State& state) {
  truck::TruckModel<float> model;
  truck::build_truck(truck::default_truck<float>(), model, nullptr);
  truck::TruckData<float> data;
  truck::TruckInputs<float> in;
  in.cg_wrench.moment_Nm = Vec3<float>(20e3f, -5e3f, 0.0f);
  for (auto _ : state) {
    benchmark::DoNotOptimize(truck::truck_step(model, data, in, 1e-3f));
    benchmark::DoNotOptimize(data.loads);
  }
}
BENCHMARK(BM_boomrt_truck_step_float);

}  // namespace
}  // namespace boomrt::bench
