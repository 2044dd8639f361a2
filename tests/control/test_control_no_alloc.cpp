// 100,000 controller ticks of the whole control chain allocate nothing: estimator,
// reference generator (with replans), envelope protection, PD + gravity and computed
// torque, saturation and the fault state machine, closed around the plant.
#include <gtest/gtest.h>

#include "alloc_counter.hpp"
#include "boomrt/control/envelope_protection.hpp"
#include "boomrt/control/fault_monitor.hpp"
#include "closed_loop.hpp"

namespace {

using boomrt::VecN;
using Vec4 = VecN<double, 4>;
using namespace boomrt::control;

TEST(ControlNoAlloc, HundredThousandTicks) {
  constexpr double dt = 1e-3;
  boomrt::Model<double, 4> model;
  ASSERT_TRUE(boomrt::build_model(boomrt::test::paper_boom_params(), model).ok());
  boomrt::test::BoomPlant<4> plant;
  plant.model = &model;
  plant.q = boomrt::test::sim1_start();
  boomrt::Data<double, 4> data;
  JointEstimator<double, 4> est;
  EstimatorConfig<double, 4> ecfg;
  ecfg.bandwidth_hz.setConstant(40.0);
  ASSERT_EQ(est.configure(ecfg), EstimatorConfigError::kOk);
  ReferenceGenerator<double, 4> ref;
  ReferenceLimits<double, 4> lim;
  lim.q_min.setConstant(-7.0);
  lim.q_max.setConstant(7.0);
  ASSERT_EQ(ref.configure(lim), ReferenceConfigError::kOk);
  ref.reset(plant.q);
  EnvelopeProtection<double, 4> env;
  ASSERT_EQ(env.configure(EnvelopeConfig<double>{}), EnvelopeConfigError::kOk);
  FaultMonitor fault;
  ASSERT_EQ(fault.configure(FaultConfig{}), FaultConfigError::kOk);
  // The estimator-compatible gains of test_closed_loop.cpp.
  PdGains<double, 4> pd = paper_pd_gains<double>();
  pd.kp[2] *= 0.5;
  pd.kd[2] *= 0.5;
  pd.kp[3] *= 0.2;
  pd.kd[3] *= 0.2;
  const auto ct = ComputedTorqueGains<double, 4>::critically_damped(4.0);
  EffortCounters ec;
  const Vec4 effort_max = Vec4::Constant(2e5);
  const Vec4 targets[2] = {boomrt::test::sim1_set(), boomrt::test::sim2_set()};

  std::size_t allocations = 0;
  double checksum = 0;
  {
    boomrt::test::AllocationScope scope;
    for (int k = 0; k < 100000; ++k) {
      if (k % 7000 == 0) ref.command(targets[(k / 7000) % 2], 3.0);  // replans mid-motion too
      Vec4 y;
      for (int i = 0; i < 4; ++i) y[i] = 1e-5 * std::round(plant.q[i] / 1e-5);
      const bool drop = (k % 1000) == 500;  // a missed sample now and then
      const auto rep = est.step(y, drop ? 0U : all_joints<4>(), dt);
      FaultInput fin;
      fin.input_valid = rep.status == EstimatorStatus::kOk;
      const FaultOutput fo = fault.step(fin);
      // Stand-in margin that dips below the warning: exercises every branch.
      const double margin = 0.2 + 0.15 * std::sin(k * 1e-3);
      const auto lim_out = env.limit(ref.current().qd, margin, margin - 0.01);
      const auto& s = ref.step(dt, lim_out.velocity_scale);
      const auto& x = est.state();
      Vec4 tau = Vec4::Zero();
      if ((k / 20000) % 2 == 0) {
        tau = pd_gravity_effort(pd, s.q, s.qd, x.q, x.qd, boomrt::gravity_torques(model, data, x.q));
      } else {
        tau = computed_torque_effort(ct, model, data, s.q, s.qd, s.qdd, x.q, x.qd);
      }
      const auto cmd = saturate_effort(tau, effort_max, ec);
      plant.step(fo.actuation == Actuation::kNone ? Vec4(boomrt::gravity_torques(model, data, plant.q)) : cmd.effort, dt);
      checksum += cmd.effort[0];
    }
    allocations = scope.allocations();
  }
  EXPECT_EQ(allocations, 0U);
  EXPECT_TRUE(std::isfinite(checksum));
  EXPECT_EQ(fault.state(), SystemState::kRun) << to_string(fault.cause());
  EXPECT_EQ(est.counters().rejected_jump, 0U);
  EXPECT_EQ(ec.non_finite_ticks, 0U);
  EXPECT_GT(env.counters().slowed_ticks, 0U);
  EXPECT_GT(ref.counters().moves_planned, 10U);
}

}  // namespace
