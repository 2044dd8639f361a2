// The stability-optimal shape for a bucket-tip target on the shipped boom and truck:
// every feasible shape put back through forward kinematics reaches the target with a
// level platform inside the limits and clear of the ground; every score equals the one
// `boomrt loads` computes by its own path (gravity rotated into frame 0, RNEA, CG
// wrench, the quasi-static solve on the slope); the choice follows its rule; a dense
// sweep of the telescope gains little over the fixed samples; the refusals say why.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "boomrt/dynamics/boom.hpp"
#include "boomrt/machine_file/machine_config.hpp"
#include "boomrt/truck/stable_tip_shape.hpp"
#include "boomrt/truck/truck.hpp"
#include "shipped_machines.hpp"

namespace {
using namespace boomrt;
namespace bt = boomrt::truck;

constexpr double kPi = 3.14159265358979323846;

struct Machine {
  config::MachineConfig<5> cfg;
  Model<double, 5> boom;
  bt::TruckModel<double> truck;
};

Machine load(double payload_kg) {
  Machine m;
  m.cfg = boomrt::test::default_machine();
  m.cfg.boom.payload.mass_kg = payload_kg;
  EXPECT_TRUE(build_model(m.cfg.boom, m.boom).ok());
  EXPECT_EQ(bt::build_truck(m.cfg.truck, m.truck, nullptr), bt::BuildStatus::kOk);
  return m;
}

// The score by the command-line tool's path: gravity rotated into frame 0 by the
// slope and the mount's yaw, the RNEA at rest, the CG wrench, the truck on its slope.
bt::Stability<double> loads_tool_score(const Machine& m, const VecN<double, 5>& q, double roll, double pitch) {
  Data<double, 5> d;
  BaseMotion<double> base;
  base.gravity_mps2 = gravity_in_frame0(m.boom.gravity_mps2, roll, pitch, m.boom.mount_yaw_rad);
  const VecN<double, 5> zero = VecN<double, 5>::Zero();
  rnea(m.boom, d, q, zero, zero, base);
  return bt::assess_truck(m.truck, cg_wrench(m.boom, mount_wrench(d)), roll, pitch, m.cfg.stability).stability;
}

// Targets over the level-platform work envelope: joint positions drawn inside the
// limits with the bucket turning the platform level (q_bucket = -(q_lower + q_upper)),
// their tip as the target.
std::vector<Vec3<double>> envelope_targets(const Machine& m, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const auto& lo = m.boom.q_min;
  const auto& hi = m.boom.q_max;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3<double>> out;
  Data<double, 5> d;
  while (static_cast<int>(out.size()) < count) {
    VecN<double, 5> q;
    for (int i = 0; i < 4; ++i) q[i] = lo[static_cast<std::size_t>(i)] + u(rng) * (hi[static_cast<std::size_t>(i)] - lo[static_cast<std::size_t>(i)]);
    q[4] = -(q[1] + q[2]);
    if (q[4] < lo[4] || q[4] > hi[4]) continue;
    forward_kinematics(m.boom, d, q);
    bool clear = d.p0_tool_m.z() + m.truck.cg_height_m >= 0.30;
    for (int i = 0; i < 5; ++i) clear = clear && d.p0_m[static_cast<std::size_t>(i)].z() + m.truck.cg_height_m >= 0.30;
    if (clear) out.push_back(m.boom.mount_position_m + m.boom.R_mount * d.p0_tool_m);
  }
  return out;
}

bt::TipShapeConfig<double> shape_config(const Machine& m) {
  bt::TipShapeConfig<double> c;
  c.warning_margin_m = m.cfg.control.executive.envelope.warning_margin;
  return c;
}

TEST(StableTipShape, EveryFeasibleShapeReachesTheTargetLevelInsideTheLimitsAndClearOfTheGround) {
  const Machine m = load(159.0);
  bt::StableTipShape<double, 5> search;
  ASSERT_EQ(search.configure(m.boom, m.truck, m.cfg.stability, shape_config(m)), TipChainError::kOk);
  const Vec3<double> g = bt::gravity_in_truck(m.truck.gravity_mps2, 0.0, 0.0);
  int feasible = 0, targets_with_a_shape = 0;
  for (const Vec3<double>& target : envelope_targets(m, 1000, 7)) {
    const auto& r = search.solve(target, g, VecN<double, 5>::Zero());
    targets_with_a_shape += r.verdict == bt::TipShapeVerdict::kOk;
    for (int k = 0; k < r.candidates; ++k) {
      const auto& c = search.candidate(k);
      if (!c.feasible) continue;
      ++feasible;
      Data<double, 5> d;
      forward_kinematics(m.boom, d, c.q);
      const Vec3<double> tip = m.boom.mount_position_m + m.boom.R_mount * d.p0_tool_m;
      EXPECT_LE((tip - target).norm(), 1e-9);
      const double heading = c.q[0];
      const Vec3<double> x = d.R0_tool.col(0);
      EXPECT_LE(std::fabs(std::atan2(x.z(), x.x() * std::cos(heading) + x.y() * std::sin(heading))), 1e-9);
      for (int i = 0; i < 5; ++i) {
        EXPECT_GE(c.q[i], m.boom.q_min[static_cast<std::size_t>(i)]);
        EXPECT_LE(c.q[i], m.boom.q_max[static_cast<std::size_t>(i)]);
        EXPECT_GE(d.p0_m[static_cast<std::size_t>(i)].z() + m.truck.cg_height_m, 0.30 - 1e-12);
      }
    }
  }
  // Every target was drawn from a feasible shape. The scan misses a target whose
  // feasible extensions all lie between two samples (a window under 25 mm): 2 in 1000.
  EXPECT_GE(targets_with_a_shape, 995);
  EXPECT_GT(feasible, 1000);
}

TEST(StableTipShape, ScoresAreTheLoadsToolsAndTheChoiceFollowsItsRule) {
  for (const double payload : {159.0, 238.5}) {
    for (const double roll : {0.0, 5.0 * kPi / 180.0}) {
      const Machine m = load(payload);
      bt::StableTipShape<double, 5> search;
      ASSERT_EQ(search.configure(m.boom, m.truck, m.cfg.stability, shape_config(m)), TipChainError::kOk);
      const Vec3<double> g = bt::gravity_in_truck(m.truck.gravity_mps2, roll, 0.0);
      for (const Vec3<double>& target : envelope_targets(m, 60, 11)) {
        const auto& r = search.solve(target, g, VecN<double, 5>::Zero());
        if (r.verdict != bt::TipShapeVerdict::kOk) continue;
        bool any_above_warning = false;
        for (int k = 0; k < r.candidates; ++k) {
          const auto& c = search.candidate(k);
          if (!c.feasible) continue;
          const bt::Stability<double> s = loads_tool_score(m, c.q, roll, 0.0);
          EXPECT_NEAR(c.min_load_ratio, s.min_load_ratio, 1e-9);
          EXPECT_NEAR(c.cop_margin_m, s.cop_margin_m, 1e-9);
          any_above_warning = any_above_warning || s.cop_margin_m >= shape_config(m).warning_margin_m;
        }
        ASSERT_GE(r.chosen, 0);
        EXPECT_EQ(r.chosen_meets_warning, any_above_warning);
        const auto& best = search.chosen();
        for (int k = 0; k < r.candidates; ++k) {
          const auto& c = search.candidate(k);
          const bool eligible = c.feasible && (!any_above_warning || c.cop_margin_m >= shape_config(m).warning_margin_m);
          if (eligible) {
            EXPECT_GE(best.min_load_ratio, c.min_load_ratio);
          }
        }
      }
    }
  }
}

TEST(StableTipShape, TheNaiveShapeIsTheFeasibleOneNearestThePresentJoints) {
  const Machine m = load(159.0);
  bt::StableTipShape<double, 5> search;
  ASSERT_EQ(search.configure(m.boom, m.truck, m.cfg.stability, shape_config(m)), TipChainError::kOk);
  const Vec3<double> g = bt::gravity_in_truck(m.truck.gravity_mps2, 0.0, 0.0);
  VecN<double, 5> q_now;
  q_now << 1.0, 0.5, 0.2, 0.3, -0.7;
  const auto& r = search.solve(envelope_targets(m, 1, 3)[0], g, q_now);
  ASSERT_EQ(r.verdict, bt::TipShapeVerdict::kOk) << bt::to_string(r.verdict);
  ASSERT_GE(r.naive, 0);
  const double nearest = (search.naive().q - q_now).norm();
  for (int k = 0; k < r.candidates; ++k) {
    if (search.candidate(k).feasible) {
      EXPECT_LE(nearest, (search.candidate(k).q - q_now).norm());
    }
  }
}

// The telescope's range in 9 samples: a sweep of 241 extensions on every branch finds
// little more.
TEST(StableTipShape, ADenseSweepOfTheTelescopeGainsLittleOverTheSamples) {
  const Machine m = load(159.0);
  bt::StableTipShape<double, 5> search;
  ASSERT_EQ(search.configure(m.boom, m.truck, m.cfg.stability, shape_config(m)), TipChainError::kOk);
  TipChain<double, 5> chain;
  ASSERT_EQ(chain.configure(m.boom), TipChainError::kOk);
  const Vec3<double> g = bt::gravity_in_truck(m.truck.gravity_mps2, 0.0, 0.0);
  double worst_gain = 0;
  int compared = 0;
  for (const Vec3<double>& target : envelope_targets(m, 40, 23)) {
    const auto& r = search.solve(target, g, VecN<double, 5>::Zero());
    if (r.verdict != bt::TipShapeVerdict::kOk || r.chosen_meets_warning == false) continue;
    const Vec3<double> t0 = m.boom.R_mount.transpose() * (target - m.boom.mount_position_m);
    double dense_best = -1;
    for (int s = 0; s <= 240; ++s) {
      for (int b = 0; b < 4; ++b) {
        VecN<double, 5> q;
        const auto st = chain.solve(t0, 0.0, 1.2 * s / 240.0, b & 1 ? TurntableBranch::kBack : TurntableBranch::kFront,
                                    b & 2 ? ElbowBranch::kDown : ElbowBranch::kUp, q);
        if (st != TipSolveStatus::kOk) continue;
        Data<double, 5> d;
        forward_kinematics(m.boom, d, q);
        bool clear = d.p0_tool_m.z() + m.truck.cg_height_m >= 0.30;
        for (int i = 0; i < 5; ++i) clear = clear && d.p0_m[static_cast<std::size_t>(i)].z() + m.truck.cg_height_m >= 0.30;
        if (!clear) continue;
        const bt::Stability<double> sc = loads_tool_score(m, q, 0.0, 0.0);
        if (sc.cop_margin_m >= shape_config(m).warning_margin_m) dense_best = std::fmax(dense_best, sc.min_load_ratio);
      }
    }
    ASSERT_GE(dense_best, 0.0);
    worst_gain = std::fmax(worst_gain, dense_best - search.chosen().min_load_ratio);
    ++compared;
  }
  EXPECT_GT(compared, 10);
  EXPECT_GE(worst_gain, 0.0);
  EXPECT_LE(worst_gain, 0.005) << "the samples miss a better shape by " << worst_gain;
  std::printf("dense sweep over %d targets: the search's choice is within %.5f of the best min load ratio\n", compared,
              worst_gain);
}

TEST(StableTipShape, RefusalsSayWhy) {
  const Machine m = load(159.0);
  bt::StableTipShape<double, 5> search;
  ASSERT_EQ(search.configure(m.boom, m.truck, m.cfg.stability, shape_config(m)), TipChainError::kOk);
  const Vec3<double> g = bt::gravity_in_truck(m.truck.gravity_mps2, 0.0, 0.0);
  const VecN<double, 5> q = VecN<double, 5>::Zero();
  const double ground = -m.truck.cg_height_m;
  EXPECT_EQ(search.solve(Vec3<double>(2.0, 5.0, ground + 0.1), g, q).verdict, bt::TipShapeVerdict::kBelowGround);
  EXPECT_EQ(search.solve(Vec3<double>(-1.2, 30.0, 3.0), g, q).verdict, bt::TipShapeVerdict::kOutOfReach);
  // High above the turntable: only booms raised past the bucket's levelling range reach.
  EXPECT_EQ(search.solve(Vec3<double>(-0.2, 0.0, 8.6), g, q).verdict, bt::TipShapeVerdict::kJointLimit);
  EXPECT_EQ(search.solve(Vec3<double>(std::nan(""), 0.0, 3.0), g, q).verdict, bt::TipShapeVerdict::kInvalidTarget);
  EXPECT_EQ(search.result().chosen, -1);
  EXPECT_FALSE(search.chosen().feasible);
}

TEST(StableTipShape, SpreadOverStepsItGivesTheSameChoice) {
  const Machine m = load(238.5);
  bt::StableTipShape<double, 5> whole, spread;
  ASSERT_EQ(whole.configure(m.boom, m.truck, m.cfg.stability, shape_config(m)), TipChainError::kOk);
  ASSERT_EQ(spread.configure(m.boom, m.truck, m.cfg.stability, shape_config(m)), TipChainError::kOk);
  const Vec3<double> g = bt::gravity_in_truck(m.truck.gravity_mps2, 0.0, 5.0 * kPi / 180.0);
  const Vec3<double> target = envelope_targets(m, 1, 4)[0];
  const auto& a = whole.solve(target, g, VecN<double, 5>::Zero());
  ASSERT_EQ(a.verdict, bt::TipShapeVerdict::kOk);
  ASSERT_EQ(spread.begin(target, g, VecN<double, 5>::Zero()), bt::TipShapeVerdict::kOk);
  int steps = 0;
  while (!spread.step(2)) ++steps;
  EXPECT_EQ(steps + 1, (spread.steps_total() + 1) / 2);
  EXPECT_EQ(spread.chosen().q, whole.chosen().q);
  EXPECT_EQ(spread.result().chosen, a.chosen);
  EXPECT_EQ(spread.result().naive, a.naive);
  EXPECT_EQ(spread.result().evaluated, a.candidates);
}

void expect_same_shape(const bt::TipShape<double, 5>& a, const bt::TipShape<double, 5>& b, int k) {
  EXPECT_EQ(a.q, b.q) << "candidate " << k;
  EXPECT_EQ(a.tip_truck_m, b.tip_truck_m) << "candidate " << k;
  EXPECT_EQ(a.extension_m, b.extension_m) << "candidate " << k;
  EXPECT_EQ(a.turntable, b.turntable) << "candidate " << k;
  EXPECT_EQ(a.elbow, b.elbow) << "candidate " << k;
  EXPECT_EQ(a.solve, b.solve) << "candidate " << k;
  EXPECT_EQ(a.feasible, b.feasible) << "candidate " << k;
  EXPECT_EQ(a.clearance_m, b.clearance_m) << "candidate " << k;
  EXPECT_EQ(a.min_load_ratio, b.min_load_ratio) << "candidate " << k;
  EXPECT_EQ(a.cop_margin_m, b.cop_margin_m) << "candidate " << k;
  EXPECT_EQ(a.tips_over, b.tips_over) << "candidate " << k;
}

void expect_same_result(const bt::TipShapeResult<double, 5>& a, const bt::TipShapeResult<double, 5>& b) {
  EXPECT_EQ(a.verdict, b.verdict);
  EXPECT_EQ(a.chosen, b.chosen);
  EXPECT_EQ(a.naive, b.naive);
  EXPECT_EQ(a.chosen_meets_warning, b.chosen_meets_warning);
  EXPECT_EQ(a.candidates, b.candidates);
  EXPECT_EQ(a.evaluated, b.evaluated);
  EXPECT_EQ(a.feasible, b.feasible);
}

// A search is a fixed number of units whatever the target; done in steps of 1, 2 or 3
// units it gives every candidate and the result bit for bit as the search done at once.
TEST(StableTipShape, InStepsOfOneTwoOrThreeUnitsItIsTheSearchDoneAtOnce) {
  using Search = bt::StableTipShape<double, 5>;
  const Machine m = load(238.5);
  Search whole, spread;
  ASSERT_EQ(whole.configure(m.boom, m.truck, m.cfg.stability, shape_config(m)), TipChainError::kOk);
  ASSERT_EQ(spread.configure(m.boom, m.truck, m.cfg.stability, shape_config(m)), TipChainError::kOk);
  static_assert(Search::kMaxSteps == 49 * 4 + 8 * (6 + 1), "scan, then 6 bisection steps and a score a slot");
  ASSERT_EQ(spread.steps_total(), Search::kMaxSteps);
  const Vec3<double> g = bt::gravity_in_truck(m.truck.gravity_mps2, 5.0 * kPi / 180.0, -2.0 * kPi / 180.0);
  std::vector<Vec3<double>> targets = envelope_targets(m, 12, 31);
  targets.push_back(Vec3<double>(-1.2, 30.0, 3.0));  // out of reach: every unit still runs
  targets.push_back(Vec3<double>(-0.2, 0.0, 8.6));   // only outside the joint limits
  VecN<double, 5> q_now;
  q_now << 1.0, 0.5, 0.2, 0.3, -0.7;
  int found = 0;
  for (const Vec3<double>& target : targets) {
    const auto& a = whole.solve(target, g, q_now);
    found += a.verdict == bt::TipShapeVerdict::kOk;
    for (const int budget : {1, 2, 3}) {
      ASSERT_EQ(spread.begin(target, g, q_now), bt::TipShapeVerdict::kOk);
      int calls = 0;
      while (!spread.done()) {
        ++calls;
        const bool last = spread.step(budget);
        EXPECT_EQ(last, spread.done());
        if (!last) {
          EXPECT_EQ(spread.result().chosen, -1) << "a choice before the search is done";
        }
      }
      EXPECT_EQ(calls, (Search::kMaxSteps + budget - 1) / budget) << "budget " << budget;
      EXPECT_TRUE(spread.step(budget));  // done stays done
      expect_same_result(spread.result(), a);
      for (int k = 0; k < a.candidates; ++k) expect_same_shape(spread.candidate(k), whole.candidate(k), k);
    }
  }
  EXPECT_GE(found, 10);
  // A refusal needs no step.
  EXPECT_EQ(spread.begin(Vec3<double>(2.0, 5.0, -m.truck.cg_height_m), g, q_now), bt::TipShapeVerdict::kBelowGround);
  EXPECT_TRUE(spread.done());
}

// What a path planner asks of a pose is what the search computed for its candidates,
// and asking between a search's steps changes nothing of it.
TEST(StableTipShape, ThePlannersQueriesAreTheSearchsOwnComputations) {
  const Machine m = load(159.0);
  bt::TipShapeConfig<double> sc = shape_config(m);
  sc.clearance_m = 0.45;
  bt::StableTipShape<double, 5> whole, spread;
  ASSERT_EQ(whole.configure(m.boom, m.truck, m.cfg.stability, sc), TipChainError::kOk);
  ASSERT_EQ(spread.configure(m.boom, m.truck, m.cfg.stability, sc), TipChainError::kOk);
  EXPECT_EQ(whole.config().clearance_m, 0.45);
  EXPECT_EQ(whole.config().warning_margin_m, sc.warning_margin_m);
  const double roll = 4.0 * kPi / 180.0;
  const Vec3<double> g = bt::gravity_in_truck(m.truck.gravity_mps2, roll, 0.0);
  const Vec3<double> target = envelope_targets(m, 1, 9)[0];
  const auto& a = whole.solve(target, g, VecN<double, 5>::Zero());
  ASSERT_EQ(a.verdict, bt::TipShapeVerdict::kOk);
  EXPECT_EQ(whole.target(), target);
  EXPECT_EQ(whole.gravity(), g);
  int solved = 0;
  for (int k = 0; k < a.candidates; ++k) {
    const auto& c = whole.candidate(k);
    if (c.solve != TipSolveStatus::kOk) continue;
    ++solved;
    EXPECT_EQ(whole.clearance_of(c.q), c.clearance_m);
    EXPECT_EQ(whole.clears_ground(c.q), c.feasible);
    if (!c.feasible) continue;
    bt::TipShape<double, 5> out;
    whole.score_pose(c.q, out);
    EXPECT_EQ(out.min_load_ratio, c.min_load_ratio);
    EXPECT_EQ(out.cop_margin_m, c.cop_margin_m);
    EXPECT_EQ(out.tips_over, c.tips_over);
  }
  EXPECT_GT(solved, 10);

  // Any pose: the lowest joint origin or the tip, and the loads tool's score.
  VecN<double, 5> q;
  q << 2.0, 0.1, -0.2, 0.5, -0.3;
  Data<double, 5> d;
  forward_kinematics(m.boom, d, q);
  double lowest = (m.boom.mount_position_m + m.boom.R_mount * d.p0_tool_m).z();
  for (int i = 0; i < 5; ++i) {
    lowest = std::fmin(lowest, m.boom.mount_position_m.z() + d.p0_m[static_cast<std::size_t>(i)].z());
  }
  EXPECT_NEAR(whole.clearance_of(q), lowest + m.truck.cg_height_m, 1e-12);
  EXPECT_EQ(whole.clears_ground(q), lowest + m.truck.cg_height_m >= 0.45);
  bt::TipShape<double, 5> out;
  whole.score_pose(q, out);
  const bt::Stability<double> s = loads_tool_score(m, q, roll, 0.0);
  EXPECT_NEAR(out.min_load_ratio, s.min_load_ratio, 1e-9);
  EXPECT_NEAR(out.cop_margin_m, s.cop_margin_m, 1e-9);
  EXPECT_EQ(out.tips_over, s.tip_over);

  ASSERT_EQ(spread.begin(target, g, VecN<double, 5>::Zero()), bt::TipShapeVerdict::kOk);
  while (!spread.step(1)) {
    (void)spread.clearance_of(q);
    spread.score_pose(q, out);
  }
  expect_same_result(spread.result(), a);
  for (int k = 0; k < a.candidates; ++k) expect_same_shape(spread.candidate(k), whole.candidate(k), k);
}

}  // namespace
