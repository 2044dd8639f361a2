// Instruction count of one control tick under callgrind, for the constant-cost claim:
// the chain estimator -> fault monitor -> envelope -> reference -> computed torque ->
// saturation on the default 5-joint boom, driven by one of three input sets:
//   0: smooth motion, margin clear;
//   1: constant input, margin in the slowed band;
//   2: fast motion with implausible jumps, missed samples, overruns, saturation,
//      margins crossing warning and limit (the fault machine leaves RUN).
//   usage: boomrt-control-callcount TICKS VARIANT
//   valgrind --tool=callgrind --toggle-collect='*control_tick*' boomrt-control-callcount 5000 0
// The collected instruction count divided by TICKS is the cost of one tick.
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "boomrt/control/effort_saturation.hpp"
#include "boomrt/control/envelope_protection.hpp"
#include "boomrt/control/fault_monitor.hpp"
#include "boomrt/control/joint_control.hpp"
#include "boomrt/control/joint_estimator.hpp"
#include "boomrt/control/reference_generator.hpp"
#include "shipped_machines.hpp"

namespace {

using namespace boomrt;
using namespace boomrt::control;
using Vec5 = VecN<double, 5>;

volatile double g_sink = 0;

struct Chain {
  Model<double, 5> model{};
  Data<double, 5> data{};
  JointEstimator<double, 5> est{};
  ReferenceGenerator<double, 5> ref{};
  EnvelopeProtection<double, 5> env{};
  FaultMonitor fault{};
  ComputedTorqueGains<double, 5> ct{};
  EffortCounters effort_counters{};
};

__attribute__((noinline)) double control_tick(Chain& c, const Vec5& y, JointMask fresh, bool overrun,
                                              double margin, const Vec5& effort_max) {
  const EstimatorReport rep = c.est.step(y, fresh, 1e-3);
  FaultInput fin;
  fin.input_valid = rep.status == EstimatorStatus::kOk;
  fin.overrun = overrun;
  const FaultOutput fo = c.fault.step(fin);
  const auto env = c.env.limit(c.ref.path_qd(), margin, margin - 0.01);
  const auto& s = c.ref.step(1e-3, env.velocity_scale);
  const auto& x = c.est.state();
  const Vec5 tau = computed_torque_effort(c.ct, c.model, c.data, s.q, s.qd, s.qdd, x.q, x.qd);
  const auto cmd = saturate_effort(tau, effort_max, c.effort_counters);
  return cmd.effort[1] + static_cast<double>(fo.state);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s TICKS VARIANT(0|1|2)\n", argv[0]);
    return 2;
  }
  const long ticks = std::atol(argv[1]);
  const int variant = std::atoi(argv[2]);
  if (ticks <= 0 || variant < 0 || variant > 2) {
    std::fprintf(stderr, "TICKS must be > 0 and VARIANT 0, 1 or 2\n");
    return 2;
  }
  static Chain c;
  if (!build_model(test::default_boom_params(), c.model).ok()) return 1;
  c.est.configure(EstimatorConfig<double, 5>{});
  ReferenceLimits<double, 5> lim;
  lim.q_min.setConstant(-7.0);
  lim.q_max.setConstant(7.0);
  c.ref.configure(lim);
  c.ref.reset(Vec5::Zero());
  c.ref.command(Vec5(1.0, 0.5, 0.5, 0.5, 0.5), 5000.0);  // still moving at the end of the run
  c.env.configure(EnvelopeConfig<double>{});
  c.fault.configure(FaultConfig{});
  c.ct = ComputedTorqueGains<double, 5>::critically_damped(4.0);
  const Vec5 wide = Vec5::Constant(1e5), narrow = Vec5::Constant(50.0);
  for (long k = 0; k < ticks; ++k) {
    const double t = static_cast<double>(k) * 1e-3;
    Vec5 y;
    for (int i = 0; i < 5; ++i) {
      y[i] = variant == 0   ? 0.3 + 0.1 * std::sin(t + i)
             : variant == 1 ? 0.0
                            : 0.3 + 0.5 * std::sin(7 * t + i) + ((k % 50) == 0 ? 1.0 : 0.0);
    }
    const JointMask fresh = variant == 2 && (k % 3) == 0 ? 0U : all_joints<5>();
    const double margin = variant == 0   ? 0.5
                          : variant == 1 ? 0.2
                                         : 0.05 + 0.4 * std::fabs(std::sin(3 * t));
    g_sink = g_sink + control_tick(c, y, fresh, variant == 2 && (k % 400) == 0, margin,
                                   variant == 2 ? narrow : wide);
  }
  std::printf("%g\n", static_cast<double>(g_sink));
  return 0;
}
