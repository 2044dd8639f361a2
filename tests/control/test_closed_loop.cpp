// PD, PD + gravity and computed-torque control closing the loop around the core
// forward dynamics of the paper's 4-joint boom, for the paper's Simulations 1 and 2.
#include <gtest/gtest.h>

#include <cstdio>

#include "closed_loop.hpp"

namespace {

using boomrt::VecN;
using namespace boomrt::test;
using Vec4 = VecN<double, 4>;

// Bounds measured on this plant (docs/control.md lists the measured values).
constexpr double kSettlePdGravityS = 100.0;
constexpr double kCtTrackRad = 1.0;
constexpr double kPdGravityTrackRad = 1.0;

struct Case {
  const char* name;
  Vec4 start, set;
};
const Case kCases[] = {{"sim1", sim1_start(), sim1_set()}, {"sim2", sim2_start(), sim2_set()}};

// The paper's step set point with PD + gravity compensation: settles to a 2 % band of
// the step (measured: see docs/control.md) and to 1e-6 rad at the end.
TEST(ClosedLoop, PdGravityStepSettles) {
  for (const Case& c : kCases) {
    LoopOptions opt;
    opt.law = Law::kPdGravity;
    opt.seconds = 20.0;
    opt.settle_band_rad = 0.02 * (c.set - c.start).cwiseAbs().maxCoeff();
    const LoopResult r = run_loop(c.start, c.set, opt);
    std::printf("%s PD+g step: 2%% settling %.3f s, final error %.3g rad\n", c.name,
                r.settle_time_s, (r.q_final - c.set).cwiseAbs().maxCoeff());
    EXPECT_GT(r.settle_time_s, 0.5) << c.name;  // it does take time: a real transient
    EXPECT_LT(r.settle_time_s, kSettlePdGravityS) << c.name;
    EXPECT_LT((r.q_final - c.set).cwiseAbs().maxCoeff(), 1e-6) << c.name;
    EXPECT_LT(r.qd_final.cwiseAbs().maxCoeff(), 1e-6) << c.name;
  }
}

// The paper's plain PD leaves a gravity error: at rest Kp e = g(q), so e is about
// g(q_set) / Kp, joint by joint.
TEST(ClosedLoop, PlainPdLeavesGravitySteadyStateError) {
  boomrt::Model<double, 4> model;
  ASSERT_TRUE(boomrt::build_model(paper_boom_params(), model).ok());
  boomrt::Data<double, 4> data;
  const Vec4 kp = boomrt::control::paper_pd_gains<double>().kp;
  for (const Case& c : kCases) {
    LoopOptions opt;
    opt.law = Law::kPd;
    opt.seconds = 30.0;
    const LoopResult r = run_loop(c.start, c.set, opt);
    ASSERT_LT(r.qd_final.cwiseAbs().maxCoeff(), 1e-6) << c.name << ": not at rest";
    const Vec4 e = c.set - r.q_final;
    const Vec4 g_ss = boomrt::gravity_torques(model, data, r.q_final);
    const Vec4 predicted = boomrt::gravity_torques(model, data, c.set).cwiseQuotient(kp);
    std::printf("%s plain PD: steady-state error [%.4g %.4g %.4g %.4g] rad, g(q_set)/Kp [%.4g %.4g %.4g %.4g]\n",
                c.name, e[0], e[1], e[2], e[3], predicted[0], predicted[1], predicted[2], predicted[3]);
    // It is there, and large: tens of milliradians on the booms.
    EXPECT_GT(e.cwiseAbs().maxCoeff(), 0.01) << c.name;
    for (int i = 0; i < 4; ++i) {
      // Exact equilibrium with the gravity torque at the final pose ...
      EXPECT_NEAR(-kp[i] * e[i] + g_ss[i], 0.0, 1e-3 * (1.0 + std::fabs(g_ss[i]))) << c.name << " joint " << i;
      // ... and to first order the size g(q_set) / Kp predicts.
      EXPECT_NEAR(e[i], -predicted[i], 0.15 * std::fabs(predicted[i]) + 1e-6) << c.name << " joint " << i;
    }
  }
}

// Computed torque on a synchronised quintic reference (4 s, the paper's settling
// time): the model matches the plant, so tracking is near exact.
TEST(ClosedLoop, ComputedTorqueTracksReference) {
  for (const Case& c : kCases) {
    LoopOptions opt;
    opt.law = Law::kComputedTorque;
    opt.use_reference = true;
    opt.move_time_s = 4.0;
    opt.seconds = 8.0;
    const LoopResult r = run_loop(c.start, c.set, opt);
    std::printf("%s CT on reference: max tracking error %.3g rad, final error %.3g rad\n", c.name,
                r.max_tracking_error, (r.q_final - c.set).cwiseAbs().maxCoeff());
    EXPECT_LT(r.max_tracking_error, kCtTrackRad) << c.name;
    EXPECT_LT((r.q_final - c.set).cwiseAbs().maxCoeff(), 1e-6) << c.name;
  }
}

// Computed torque on the paper's step set point (no reference): critically damped
// error dynamics, wn = 4 rad/s: 2 % settling at about 5.8 / wn = 1.46 s.
TEST(ClosedLoop, ComputedTorqueStepSettlesAsDesigned) {
  for (const Case& c : kCases) {
    LoopOptions opt;
    opt.law = Law::kComputedTorque;
    opt.seconds = 6.0;
    opt.settle_band_rad = 0.02 * (c.set - c.start).cwiseAbs().maxCoeff();
    const LoopResult r = run_loop(c.start, c.set, opt);
    std::printf("%s CT step: 2%% settling %.3f s\n", c.name, r.settle_time_s);
    // (1 + wn t) exp(-wn t) = 0.02 at wn t = 5.83.
    EXPECT_NEAR(r.settle_time_s, 5.834 / 4.0, 0.01) << c.name;
  }
}

// The full chain the ECU runs: quantised position samples -> estimator -> PD + g on
// the reference -> saturation -> plant.
TEST(ClosedLoop, PdGravityWithEstimatorAndReference) {
  for (const Case& c : kCases) {
    LoopOptions opt;
    opt.law = Law::kPdGravity;
    opt.use_estimator = true;
    opt.use_reference = true;
    opt.seconds = 20.0;
    opt.effort_max = 1.2e5;
    const LoopResult r = run_loop(c.start, c.set, opt);
    std::printf("%s PD+g, estimator, reference: max tracking error %.3g rad, final error %.3g rad\n",
                c.name, r.max_tracking_error, (r.q_final - c.set).cwiseAbs().maxCoeff());
    EXPECT_LT(r.max_tracking_error, kPdGravityTrackRad) << c.name;
    EXPECT_LT((r.q_final - c.set).cwiseAbs().maxCoeff(), 1e-4) << c.name;
  }
}

}  // namespace
