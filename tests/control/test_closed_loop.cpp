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
// PD + g step: measured 2.66 s (sim 1), 3.86 s (sim 2); the paper reports "about 4 s".
constexpr double kSettlePdGravityS = 4.5;
// Computed torque on the reference: measured 5.0e-4 rad (sim 1), 3.1e-4 rad (sim 2).
constexpr double kCtTrackRad = 1e-3;
// PD + g with the estimator on the reference: measured 0.0525 rad (sim 1), 0.0236 (sim 2).
constexpr double kPdGravityTrackRad = 0.06;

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

// The paper's plain PD leaves a gravity error: at rest Kp e = g(q_set - e). The
// prediction from statics alone (fixed point of e = g(q_set - e) / Kp, first step
// e = g(q_set) / Kp) must match the simulated rest pose.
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
    const Vec4 first_order = boomrt::gravity_torques(model, data, c.set).cwiseQuotient(kp);
    Vec4 fixed_point = first_order;
    for (int it = 0; it < 200; ++it) {
      fixed_point = boomrt::gravity_torques(model, data, Vec4(c.set - fixed_point)).cwiseQuotient(kp);
    }
    std::printf("%s plain PD: steady-state error [%.4g %.4g %.4g %.4g] rad, statics [%.4g %.4g %.4g %.4g], "
                "g(q_set)/Kp [%.4g %.4g %.4g %.4g]\n",
                c.name, e[0], e[1], e[2], e[3], fixed_point[0], fixed_point[1], fixed_point[2],
                fixed_point[3], first_order[0], first_order[1], first_order[2], first_order[3]);
    // It is there, and large: 0.31 rad on the lower boom, 0.21 on the upper boom.
    EXPECT_GT(e[1], 0.25) << c.name;
    EXPECT_GT(e[2], 0.15) << c.name;
    EXPECT_NEAR(e[0], 0.0, 1e-9) << c.name;  // the turntable axis is vertical: no gravity
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(e[i], fixed_point[i], 1e-6) << c.name << " joint " << i;
      // g(q_set) / Kp gives its size (within 40 %: g changes as the boom sags).
      EXPECT_NEAR(e[i], first_order[i], 0.4 * std::fabs(first_order[i]) + 1e-9) << c.name << " joint " << i;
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

// The full chain the ECU runs: quantised position samples (1e-5 rad) -> estimator
// -> control law on the reference -> saturation -> plant.
// Computed torque works with the default 20 Hz estimator. The paper's PD gains do
// not: the bucket's Kd (46,500) over its effective inertia (1 / (M^-1)_44 = 29 kg m^2)
// is a 1,600 1/s velocity loop, far beyond what an estimated velocity supports (it
// limit-cycles at the saturation limits); PD + g runs here with a 40 Hz estimator,
// the upper boom's gains halved and the bucket's divided by 5 (docs/control.md).
TEST(ClosedLoop, ComputedTorqueWithEstimatorAndReference) {
  for (const Case& c : kCases) {
    LoopOptions opt;
    opt.law = Law::kComputedTorque;
    opt.use_estimator = true;
    opt.use_reference = true;
    opt.seconds = 12.0;
    opt.effort_max = 1.2e5;
    const LoopResult r = run_loop(c.start, c.set, opt);
    std::printf("%s CT, estimator, reference: max tracking error %.3g rad, final error %.3g rad\n",
                c.name, r.max_tracking_error, (r.q_final - c.set).cwiseAbs().maxCoeff());
    EXPECT_LT(r.max_tracking_error, 1e-3) << c.name;
    EXPECT_LT((r.q_final - c.set).cwiseAbs().maxCoeff(), 1e-4) << c.name;
    EXPECT_EQ(r.saturated_ticks, 0U) << c.name;
  }
}

TEST(ClosedLoop, PdGravityWithEstimatorAndReference) {
  for (const Case& c : kCases) {
    LoopOptions opt;
    opt.law = Law::kPdGravity;
    opt.use_estimator = true;
    opt.estimator_bandwidth_hz = 40.0;
    opt.pd.kp[2] *= 0.5;
    opt.pd.kd[2] *= 0.5;
    opt.pd.kp[3] *= 0.2;
    opt.pd.kd[3] *= 0.2;
    opt.use_reference = true;
    opt.seconds = 12.0;
    opt.effort_max = 1.2e5;
    const LoopResult r = run_loop(c.start, c.set, opt);
    std::printf("%s PD+g, estimator, reference: max tracking error %.3g rad, final error %.3g rad\n",
                c.name, r.max_tracking_error, (r.q_final - c.set).cwiseAbs().maxCoeff());
    EXPECT_LT(r.max_tracking_error, kPdGravityTrackRad) << c.name;
    EXPECT_LT((r.q_final - c.set).cwiseAbs().maxCoeff(), 1e-4) << c.name;
    EXPECT_EQ(r.saturated_ticks, 0U) << c.name;
  }
}

// With the paper's gains and true velocity (no estimator) PD + g tracks the reference.
TEST(ClosedLoop, PdGravityPaperGainsTrackReference) {
  for (const Case& c : kCases) {
    LoopOptions opt;
    opt.law = Law::kPdGravity;
    opt.use_reference = true;
    opt.seconds = 12.0;
    const LoopResult r = run_loop(c.start, c.set, opt);
    std::printf("%s PD+g (true state), reference: max tracking error %.3g rad, final error %.3g rad\n",
                c.name, r.max_tracking_error, (r.q_final - c.set).cwiseAbs().maxCoeff());
    EXPECT_LT(r.max_tracking_error, kPdGravityTrackRad) << c.name;
    EXPECT_LT((r.q_final - c.set).cwiseAbs().maxCoeff(), 1e-5) << c.name;  // measured 1.9e-6
  }
}

}  // namespace
