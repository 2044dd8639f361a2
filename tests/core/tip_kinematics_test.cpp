// Tip-space kinematics against forward kinematics and against a numerical solver:
// 10,000 random reachable targets on each shipped boom (joint positions drawn inside
// the limits, the target their tip and platform pitch), every branch's closed-form
// solution put back through forward kinematics, and Newton's method on a
// finite-difference Jacobian converging to the same joints.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "boom_fixtures.hpp"
#include "boomrt/dynamics/tip_kinematics.hpp"

namespace {
using namespace boomrt;
using boomrt::test::default_boom_params;
using boomrt::test::make;
using boomrt::test::paper_boom_params;

constexpr int kTargets = 10000;

template <int N>
VecN<double, N> random_q(const Model<double, N>& m, std::mt19937_64& rng) {
  VecN<double, N> q;
  for (int i = 0; i < N; ++i) {
    const auto k = static_cast<std::size_t>(i);
    q[i] = std::uniform_real_distribution<double>(m.q_min[k], m.q_max[k])(rng);
  }
  return q;
}

double wrapped(double a) { return std::remainder(a, 2.0 * M_PI); }

template <int N>
double joint_distance(const Model<double, N>& m, const VecN<double, N>& a, const VecN<double, N>& b) {
  double d = 0;
  for (int i = 0; i < N; ++i) {
    const double e = m.type[static_cast<std::size_t>(i)] == JointType::kRevolute ? wrapped(a[i] - b[i]) : a[i] - b[i];
    d = std::fmax(d, std::fabs(e));
  }
  return d;
}

// Newton's method on (tip, platform) with the free joint held, the Jacobian by
// central differences: an independent inverse to compare the closed form with.
template <int N>
bool newton_solve(const Model<double, N>& m, const TipPose<double>& target, int free_joint, VecN<double, N>& q) {
  Data<double, N> d;
  std::array<int, 4> unknowns{};
  int n = 0;
  for (int i = 0; i < N && n < 4; ++i) {
    if (i != free_joint) unknowns[static_cast<std::size_t>(n++)] = i;
  }
  const auto residual = [&](const VecN<double, N>& x) {
    const TipPose<double> p = tip_pose(m, d, x);
    Eigen::Vector4d r;
    r << p.p0_m - target.p0_m, wrapped(p.platform_rad - target.platform_rad);
    return r;
  };
  for (int iter = 0; iter < 50; ++iter) {
    const Eigen::Vector4d r = residual(q);
    if (r.norm() < 1e-13) return true;
    Eigen::Matrix4d j;
    for (int c = 0; c < 4; ++c) {
      VecN<double, N> hi = q, lo = q;
      const int i = unknowns[static_cast<std::size_t>(c)];
      hi[i] += 1e-6;
      lo[i] -= 1e-6;
      j.col(c) = (residual(hi) - residual(lo)) / 2e-6;
    }
    const Eigen::Vector4d step = j.fullPivLu().solve(r);
    for (int c = 0; c < 4; ++c) q[unknowns[static_cast<std::size_t>(c)]] -= step[c];
  }
  return residual(q).norm() < 1e-12;
}

template <int N>
void round_trips(const Model<double, N>& m, std::uint64_t seed) {
  TipChain<double, N> chain;
  ASSERT_EQ(chain.configure(m), TipChainError::kOk) << to_string(chain.error());
  Data<double, N> d;
  std::mt19937_64 rng(seed);
  double worst_tip = 0, worst_platform = 0, worst_newton = 0;
  int found_original = 0, newton_converged = 0;
  for (int k = 0; k < kTargets; ++k) {
    const VecN<double, N> q_true = random_q(m, rng);
    const TipPose<double> target = tip_pose(m, d, q_true);
    const double free = chain.has_free_joint() ? q_true[chain.free_joint()] : 0.0;
    bool original = false;
    std::array<VecN<double, N>, 4> reached{};
    std::array<bool, 4> ok{};
    int n_reached = 0;
    for (const TurntableBranch tb : {TurntableBranch::kFront, TurntableBranch::kBack}) {
      for (const ElbowBranch eb : {ElbowBranch::kUp, ElbowBranch::kDown}) {
        VecN<double, N> q;
        const TipSolveStatus st = chain.solve(target.p0_m, target.platform_rad, free, tb, eb, q);
        if (st == TipSolveStatus::kUnreachable) continue;  // a branch may not reach it
        const TipPose<double> got = tip_pose(m, d, q);
        worst_tip = std::fmax(worst_tip, (got.p0_m - target.p0_m).norm());
        worst_platform = std::fmax(worst_platform, std::fabs(wrapped(got.platform_rad - target.platform_rad)));
        if (st == TipSolveStatus::kOk && joint_distance(m, q, q_true) < 1e-7) original = true;
        ok[static_cast<std::size_t>(n_reached)] = st == TipSolveStatus::kOk;
        reached[static_cast<std::size_t>(n_reached++)] = q;
      }
    }
    // Newton from 0.05 off each solution inside the limits must land on one of the
    // closed form's solutions (near a singular pose it may cross to another branch).
    for (int s = 0; s < n_reached; ++s) {
      if (!ok[static_cast<std::size_t>(s)]) continue;
      VecN<double, N> qn = reached[static_cast<std::size_t>(s)];
      for (int i = 0; i < N; ++i) {
        if (i != chain.free_joint()) qn[i] += 0.05 * (i % 2 == 0 ? 1.0 : -1.0);
      }
      if (!newton_solve(m, target, chain.free_joint(), qn)) continue;
      ++newton_converged;
      double nearest = 1e9;
      for (int r = 0; r < n_reached; ++r) {
        nearest = std::fmin(nearest, joint_distance(m, qn, reached[static_cast<std::size_t>(r)]));
      }
      worst_newton = std::fmax(worst_newton, nearest);
    }
    found_original += original ? 1 : 0;
  }
  EXPECT_LE(worst_tip, 1e-9) << "closed form put through forward kinematics: tip error [m]";
  EXPECT_LE(worst_platform, 1e-9) << "platform pitch error [rad]";
  EXPECT_EQ(found_original, kTargets) << "a target whose own joint positions no branch returned";
  EXPECT_GE(newton_converged, kTargets) << "the numerical solver converged too rarely";
  EXPECT_LE(worst_newton, 1e-7) << "a solution Newton found that no branch of the closed form gives [rad or m]";
}

TEST(TipKinematics, DefaultBoomClosedFormMatchesForwardKinematicsAndNewton) {
  round_trips<5>(make<5>(default_boom_params()), 11);
}

TEST(TipKinematics, PaperBoomWithoutTelescopeMatchesForwardKinematicsAndNewton) {
  round_trips<4>(make<4>(paper_boom_params()), 12);
}

TEST(TipKinematics, ATargetBeyondTheReachIsUnreachableOnEveryBranch) {
  const Model<double, 5> m = make<5>(default_boom_params());
  TipChain<double, 5> chain;
  ASSERT_EQ(chain.configure(m), TipChainError::kOk);
  VecN<double, 5> q;
  for (const TurntableBranch tb : {TurntableBranch::kFront, TurntableBranch::kBack}) {
    for (const ElbowBranch eb : {ElbowBranch::kUp, ElbowBranch::kDown}) {
      EXPECT_EQ(chain.solve(Vec3<double>(40.0, 0.0, 2.0), 0.0, chain.free_max(), tb, eb, q),
                TipSolveStatus::kUnreachable);
    }
  }
}

TEST(TipKinematics, AChainOutOfThePlaneIsRefused) {
  ModelParams<double, 5> p = default_boom_params();
  p.joints[2].dh.d_m = 0.2;  // the upper boom offset sideways
  const Model<double, 5> m = make<5>(p);
  TipChain<double, 5> chain;
  EXPECT_EQ(chain.configure(m), TipChainError::kNotPlanar);
  VecN<double, 5> q;
  EXPECT_EQ(chain.solve(Vec3<double>(3.0, 0.0, 4.0), 0.0, 0.0, TurntableBranch::kFront, ElbowBranch::kUp, q),
            TipSolveStatus::kNotConfigured);
}

}  // namespace
