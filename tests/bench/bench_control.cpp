// Control building blocks on the default 5-joint boom, one tick each: the
// estimator, the reference generator (per-tick sample and a mid-motion replan),
// PD + gravity (RNE gravity pass + law + saturation), computed torque (one RNE pass
// + saturation), envelope protection and the fault state machine. Inputs cycle over
// a table of states so that no branch is always predicted the same way.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>

#include "shipped_machines.hpp"
#include "boomrt/control/default_gains.hpp"
#include "boomrt/control/effort_saturation.hpp"
#include "boomrt/control/envelope_protection.hpp"
#include "boomrt/control/fault_monitor.hpp"
#include "boomrt/control/joint_control.hpp"
#include "boomrt/control/joint_estimator.hpp"
#include "boomrt/control/reference_generator.hpp"

namespace boomrt::bench {
namespace {

using Vec5 = VecN<double, 5>;
constexpr std::size_t kControlStates = 64;
constexpr double kDt = 1e-3;

struct ControlBench {
  Model<double, 5> model{};
  std::array<Vec5, kControlStates> q{}, qd{}, q_ref{}, qd_ref{}, qdd_ref{};
  ControlBench() {
    build_model(test::default_boom_params(), model);
    for (std::size_t k = 0; k < kControlStates; ++k) {
      const double s = static_cast<double>(k);
      for (int i = 0; i < 5; ++i) {
        const double di = static_cast<double>(i);
        q[k][i] = 0.3 + 0.4 * std::sin(0.37 * s + di);
        qd[k][i] = 0.2 * std::cos(0.53 * s + 2 * di);
        q_ref[k][i] = q[k][i] + 0.01 * std::sin(1.1 * s + di);
        qd_ref[k][i] = qd[k][i] + 0.02 * std::cos(0.7 * s);
        qdd_ref[k][i] = 0.1 * std::sin(0.9 * s + di);
      }
    }
  }
};

const ControlBench& control_bench() {
  static const ControlBench b;
  return b;
}

void BM_boomrt_estimator(benchmark::State& state) {
  control::JointEstimator<double, 5> est;
  est.configure(control::EstimatorConfig<double, 5>{});
  std::size_t k = 0;
  for (auto _ : state) {
    const double t = static_cast<double>(k++) * kDt;
    Vec5 y;
    for (int i = 0; i < 5; ++i) y[i] = 0.5 * std::sin(t + i);
    // One tick in 16 without a sample.
    benchmark::DoNotOptimize(est.step(y, (k & 15U) == 0 ? 0U : control::all_joints<5>(), kDt));
    benchmark::DoNotOptimize(est.state());
  }
}
BENCHMARK(BM_boomrt_estimator);

control::ReferenceLimits<double, 5> bench_limits() {
  control::ReferenceLimits<double, 5> l;
  l.q_min << -0.26, 0.0, -0.23, 0.0, 0.0;
  l.q_max << 6.45, 1.57, 1.39, 1.2, 1.32;
  l.qd_max << 0.3, 0.2, 0.25, 0.3, 0.4;
  l.qdd_max << 0.3, 0.2, 0.3, 0.3, 0.5;
  return l;
}

void BM_boomrt_reference(benchmark::State& state) {
  control::ReferenceGenerator<double, 5> gen;
  gen.configure(bench_limits());
  gen.reset(Vec5(0.0, 0.26, 0.0, 0.0, 0.0));
  const Vec5 a(0.0, 0.26, 0.0, 0.0, 0.0), b(1.0472, 0.8, 0.5, 1.0, 0.6);
  std::size_t k = 0;
  for (auto _ : state) {
    if (gen.current().arrived) gen.command((k++ & 1U) != 0U ? a : b, 2.0);
    benchmark::DoNotOptimize(gen.step(kDt));
  }
}
BENCHMARK(BM_boomrt_reference);

// A new set point mid-motion (the time-scaling search): the worst case of command().
void BM_boomrt_reference_replan(benchmark::State& state) {
  control::ReferenceGenerator<double, 5> gen;
  gen.configure(bench_limits());
  const Vec5 a(0.0, 0.26, 0.0, 0.0, 0.0), b(1.0472, 0.8, 0.5, 1.0, 0.6), c(0.5, 0.4, 0.9, 0.2, 0.1);
  gen.reset(a);
  gen.command(b, 2.0);
  for (int k = 0; k < 2500; ++k) gen.step(kDt);
  // The command and the steps its search runs over, to the step the new move takes over.
  using Gen = control::ReferenceGenerator<double, 5>;
  for (auto _ : state) {
    Gen g = gen;
    benchmark::DoNotOptimize(g.command(c, 1.0));
    for (int k = 0; k < Gen::kReplanSteps; ++k) benchmark::DoNotOptimize(g.step(kDt));
  }
}
BENCHMARK(BM_boomrt_reference_replan);

void BM_boomrt_pd_gravity(benchmark::State& state) {
  const ControlBench& b = control_bench();
  Data<double, 5> data;
  const control::PdGains<double, 5> gains = control::default_pd_gains<double>();
  const Vec5 effort_max = Vec5::Constant(1.5e5);
  control::EffortCounters counters;
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ % kControlStates;
    const Vec5 tau = control::pd_gravity_effort(gains, b.q_ref[i], b.qd_ref[i], b.q[i], b.qd[i],
                                                gravity_torques(b.model, data, b.q[i]));
    benchmark::DoNotOptimize(control::saturate_effort(tau, effort_max, counters));
  }
}
BENCHMARK(BM_boomrt_pd_gravity);

void BM_boomrt_computed_torque(benchmark::State& state) {
  const ControlBench& b = control_bench();
  Data<double, 5> data;
  const auto gains = control::ComputedTorqueGains<double, 5>::critically_damped(4.0);
  const Vec5 effort_max = Vec5::Constant(1.5e5);
  control::EffortCounters counters;
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ % kControlStates;
    const Vec5 tau = control::computed_torque_effort(gains, b.model, data, b.q_ref[i], b.qd_ref[i],
                                                     b.qdd_ref[i], b.q[i], b.qd[i]);
    benchmark::DoNotOptimize(control::saturate_effort(tau, effort_max, counters));
  }
}
BENCHMARK(BM_boomrt_computed_torque);

void BM_boomrt_envelope(benchmark::State& state) {
  const ControlBench& b = control_bench();
  control::EnvelopeProtection<double, 5> env;
  env.configure(control::EnvelopeConfig<double>{});
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ % kControlStates;
    const double m = 0.05 + 0.4 * static_cast<double>(i) / kControlStates;
    benchmark::DoNotOptimize(env.limit(b.qd[i], m, m - 0.01 * std::sin(static_cast<double>(i))));
  }
}
BENCHMARK(BM_boomrt_envelope);

void BM_boomrt_fault_monitor(benchmark::State& state) {
  control::FaultMonitor fm;
  fm.configure(control::FaultConfig{});
  std::size_t k = 0;
  for (auto _ : state) {
    control::FaultInput in;
    in.input_valid = (k % 97) != 0;
    in.overrun = (k % 1999) == 0;
    ++k;
    benchmark::DoNotOptimize(fm.step(in));
  }
}
BENCHMARK(BM_boomrt_fault_monitor);

}  // namespace
}  // namespace boomrt::bench
