// Control laws and saturation against independent evaluations: the PD formula by
// hand, computed torque against M(q) a + h(q, qd) from the mass matrix and RNE.
#include <gtest/gtest.h>

#include <cmath>

#include "boomrt/control/default_gains.hpp"
#include "boomrt/control/effort_saturation.hpp"
#include "boomrt/control/joint_control.hpp"
#include "shipped_machines.hpp"

namespace {

using boomrt::VecN;
using Vec4 = VecN<double, 4>;
using namespace boomrt::control;

const Vec4 kZero = Vec4::Zero();

TEST(JointControl, PaperPdSignCorrected) {
  const PdGains<double, 4> g = paper_pd_gains<double>();
  const Vec4 q_ref(1.0472, 0.261799, 0.0, 0.0);
  const Vec4 q(0.0, 0.261799, 0.1, -0.05);
  const Vec4 qd(0.2, 0.0, -0.1, 0.0);
  const Vec4 tau = pd_effort(g, q_ref, kZero, q, qd);
  // tau = Kp (q_ref - q) - Kd qd, joint by joint (to rounding: targets with fused
  // multiply-add, such as aarch64, round the sums differently).
  EXPECT_NEAR(tau[0], 95000 * 1.0472 - 85500 * 0.2, 1e-9);
  EXPECT_NEAR(tau[1], 0.0, 1e-9);
  EXPECT_NEAR(tau[2], 62000 * -0.1 - 66000 * -0.1, 1e-9);
  EXPECT_NEAR(tau[3], 37000 * 0.05, 1e-9);
  // Positive error drives positive effort (the paper's eq 55 had it reversed).
  EXPECT_GT(pd_effort(g, Vec4(Vec4::Constant(0.1)), kZero, kZero, kZero).minCoeff(), 0.0);
  const Vec4 grav(1.0, -2.0, 3.0, -4.0);
  EXPECT_EQ(pd_gravity_effort(g, q_ref, kZero, q, qd, grav), tau + grav);
  const PdGains<double, 5> g5 = default_pd_gains<double>();
  EXPECT_EQ(g5.kp[0], 95000);
  EXPECT_EQ(g5.kd[4], 46500);
}

TEST(JointControl, ComputedTorqueEqualsMassMatrixTimesCommandPlusBias) {
  boomrt::Model<double, 4> model;
  ASSERT_TRUE(boomrt::build_model(boomrt::test::paper_boom_params(), model).ok());
  boomrt::Data<double, 4> data, ref;
  const auto gains = ComputedTorqueGains<double, 4>::critically_damped(4.0);
  const Vec4 q_ref(0.9, 0.4, 0.3, 0.2), qd_ref(0.1, -0.05, 0.2, 0.0), qdd_ref(0.3, 0.1, -0.2, 0.4);
  const Vec4 q(0.8, 0.45, 0.25, 0.1), qd(0.15, -0.02, 0.1, 0.05);
  const Vec4 tau = computed_torque_effort(gains, model, data, q_ref, qd_ref, qdd_ref, q, qd);
  const Vec4 a_cmd = qdd_ref + 16.0 * (q_ref - q) + 8.0 * (qd_ref - qd);
  const boomrt::MatN<double, 4> M = boomrt::mass_matrix(model, ref, q);
  const Vec4 h = boomrt::rnea(model, ref, q, qd, Vec4(Vec4::Zero()));
  const Vec4 expected = M * a_cmd + h;
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(tau[i], expected[i], 1e-9 * (1 + std::fabs(expected[i])));
  // Through the plant: forward dynamics with this effort gives qdd = a_cmd.
  boomrt::forward_dynamics(model, ref, q, qd, tau);
  EXPECT_NEAR((ref.qdd - a_cmd).norm(), 0.0, 1e-9);
}

TEST(EffortSaturation, ClipsAndReportsJoints) {
  EffortCounters c;
  const Vec4 lim(1000, 2000, 3000, 4000);
  const auto out = saturate_effort(Vec4(1500, -100, -3500, 4000), lim, c);
  EXPECT_EQ(out.effort, Vec4(1000, -100, -3000, 4000));
  EXPECT_EQ(out.requested, Vec4(1500, -100, -3500, 4000));
  EXPECT_EQ(out.saturated, JointMask{0b0101});
  EXPECT_EQ(out.status, EffortStatus::kSaturated);
  EXPECT_EQ(c.saturated_ticks, 1U);
  const auto ok = saturate_effort(Vec4(1, 2, 3, 4), lim, c);
  EXPECT_EQ(ok.status, EffortStatus::kOk);
  EXPECT_EQ(ok.saturated, 0U);
  const auto bad = saturate_effort(Vec4(1, std::nan(""), 3, 4), lim, c);
  EXPECT_EQ(bad.status, EffortStatus::kNonFiniteInput);
  EXPECT_EQ(bad.effort, Vec4::Zero());
  EXPECT_EQ(c.non_finite_ticks, 1U);
  EXPECT_EQ(c.saturated_ticks, 1U);
}

}  // namespace
