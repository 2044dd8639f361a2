// A replan in motion, searched over several ticks: the search done in bounded
// increments finds what the search done at once finds, never does more than its
// share per call, and the new move takes effect a fixed number of steps after the
// command, from the state the old move reached then.
#include <gtest/gtest.h>

#include <cmath>

#include "boom_reference_limits.hpp"
#include "boomrt/control/reference_generator.hpp"

namespace {

using boomrt::VecN;
using boomrt::control::ReferenceGenerator;
using boomrt::control::ReferenceStatus;
using boomrt::control::ReplanSearch;
using boomrt::control::ReplanSearchState;

constexpr double kDt = 1e-3;
using Vec4 = VecN<double, 4>;
using Gen = ReferenceGenerator<double, 4>;

using boomrt::test::boom_limits;

// Start states in motion and targets, reversals among them.
struct Case {
  Vec4 qd0;
  Vec4 target;
};
const Case kCases[] = {
    {Vec4(0.29, 0.1, -0.2, 0.3), Vec4(1.5, 0.9, 0.1, 1.0)},
    {Vec4(0.29, 0.19, 0.2, 0.39), Vec4(0.6, 0.5, 0.4, 0.6)},   // reversal of every joint
    {Vec4(-0.1, 0.05, 0.24, -0.35), Vec4(0.5, 0.52, 0.35, 0.45)},
    {Vec4(0.3, 0.2, 0.25, 0.4), Vec4(0.51, 0.5, 0.41, 0.52)},  // barely any room to stop
};
const Vec4 kStart(0.5, 0.5, 0.4, 0.5);
const Vec4 kStartQdd(0.1, -0.1, 0.05, 0.2);

TEST(ReplanSearch, InIncrementsFindsWhatTheSearchAtOnceFinds) {
  const auto lim = boom_limits();
  int found = 0;
  for (const Case& c : kCases) {
    for (double duration : {0.0, 1.0, 4.0}) {
      const double T0 = boomrt::control::first_replan_candidate(lim, kStart, c.qd0, c.target, duration, false);
      double T_once = 0;
      const ReplanSearchState once =
          boomrt::control::search_at_once(lim, kStart, c.qd0, kStartQdd, c.target, T0, T_once);
      for (int share : {1, 2, 3}) {
        ReplanSearch<double, 4> s;
        s.begin(kStart, c.qd0, kStartQdd, c.target, T0);
        while (s.advance(lim, share) == ReplanSearchState::kSearching) {
        }
        ASSERT_EQ(s.state(), once);
        if (once == ReplanSearchState::kFound) {
          EXPECT_EQ(s.duration_s(), T_once);  // bit for bit
        }
      }
      if (once == ReplanSearchState::kFound) ++found;
    }
  }
  // Both outcomes are exercised: found moves and refusals.
  EXPECT_GT(found, 0);
  EXPECT_LT(found, 12);
}

TEST(ReplanSearch, NoCallDoesMoreThanItsShareAndTheSearchEnds) {
  const auto lim = boom_limits();
  for (const Case& c : kCases) {
    ReplanSearch<double, 4> s;
    s.begin(kStart, c.qd0, kStartQdd, c.target, 1e-3);  // a first candidate far too short
    int calls = 0;
    int before = 0;
    while (s.advance(lim, 2) == ReplanSearchState::kSearching) {
      ASSERT_LE(s.evaluations() - before, 2);
      before = s.evaluations();
      ++calls;
    }
    EXPECT_LE(s.evaluations(), 12 * 4);  // 12 candidates x 4 joints at most
    EXPECT_LE(calls, 24);
  }
}

// Mid-move: the old move goes on unchanged for kReplanSteps - 1 steps; on the
// kReplanSteps-th the new move takes over where the old one is then, and it is the
// move the search done at once plans from there.
TEST(ReferenceGenerator, ReplanInMotionTakesEffectAfterItsStepsFromWhereTheMoveIsThen) {
  const auto lim = boom_limits();
  Gen gen;
  gen.configure(lim);
  gen.reset(Vec4(0.0, 0.3, 0.0, 0.0));
  ASSERT_EQ(gen.command(Vec4(1.0, 0.8, 0.9, 1.0), 2.0), ReferenceStatus::kOk);
  for (int k = 0; k < 1500; ++k) gen.step(kDt);
  Gen old_move = gen;  // the same generator without the new set point
  const Vec4 target(0.2, 0.5, 0.3, 0.4);
  ASSERT_EQ(gen.command(target, 1.5), ReferenceStatus::kOk);
  EXPECT_TRUE(gen.planning());
  for (int k = 1; k < Gen::kReplanSteps; ++k) {
    EXPECT_EQ(gen.step(kDt).q, old_move.step(kDt).q) << "step " << k;
    EXPECT_TRUE(gen.planning());
  }
  // Where the old move is on the replan's step, and the plan from there at once.
  const auto at_switch = old_move.step(kDt);
  const double T0 = boomrt::control::first_replan_candidate(lim, at_switch.q, at_switch.qd, target, 1.5, false);
  double T_once = 0;
  ASSERT_EQ(boomrt::control::search_at_once(lim, at_switch.q, at_switch.qd, at_switch.qdd, target, T0, T_once),
            ReplanSearchState::kFound);
  ReferenceStatus st = ReferenceStatus::kBadDt;
  const auto s = gen.step(kDt, 1.0, &st);
  EXPECT_EQ(st, ReferenceStatus::kOk);
  EXPECT_FALSE(gen.planning());
  EXPECT_EQ(gen.target(), target);
  EXPECT_NEAR(gen.duration_s(), T_once, 1e-9);
  EXPECT_NEAR((s.q - at_switch.q).norm(), 0.0, 1e-9);
  EXPECT_NEAR((s.qd - at_switch.qd).norm(), 0.0, 1e-9);
  EXPECT_NEAR((s.qdd - at_switch.qdd).norm(), 0.0, 1e-9);
  int k = 0;
  while (!gen.step(kDt).arrived && k < 20000) ++k;
  EXPECT_EQ(gen.current().q, target);
  EXPECT_NEAR((k + 1) * kDt, T_once, 2 * kDt);
}

// A replan no duration can make keep the limits (the range shrunk under a fast move):
// refused on its kReplanSteps-th step, and the old move goes on untouched.
TEST(ReferenceGenerator, InfeasibleReplanIsRefusedOnItsStepAndTheMoveGoesOn) {
  auto lim = boom_limits();
  Gen gen;
  gen.configure(lim);
  gen.reset(Vec4(0.0, 0.3, 0.0, 0.0));
  gen.command(Vec4(1.0, 0.3, 0.0, 0.0), 0.0);
  for (int k = 0; k < 3000; ++k) gen.step(kDt);
  ASSERT_GT(gen.current().qd[0], 0.25);
  Gen old_move = gen;
  lim.q_max[0] = gen.current().q[0] + 0.05;  // less than the stopping distance
  ASSERT_EQ(gen.configure(lim), boomrt::control::ReferenceConfigError::kOk);
  ASSERT_EQ(gen.command(Vec4(lim.q_max[0], 0.3, 0.0, 0.0), 0.0), ReferenceStatus::kOk);
  ReferenceStatus st = ReferenceStatus::kOk;
  for (int k = 1; k <= Gen::kReplanSteps; ++k) {
    const auto& s = gen.step(kDt, 1.0, &st);
    EXPECT_EQ(s.q, old_move.step(kDt).q);
    EXPECT_EQ(st, k < Gen::kReplanSteps ? ReferenceStatus::kOk : ReferenceStatus::kReplanInfeasible) << k;
  }
  EXPECT_FALSE(gen.planning());
  EXPECT_EQ(gen.counters().refused_infeasible, 1U);
  EXPECT_EQ(gen.target(), Vec4(1.0, 0.3, 0.0, 0.0));
}

// At rest nothing is searched: the move is planned by the command itself.
TEST(ReferenceGenerator, SetPointAtRestIsPlannedAtOnce) {
  Gen gen;
  gen.configure(boom_limits());
  gen.reset(Vec4(0.0, 0.3, 0.0, 0.0));
  ASSERT_EQ(gen.command(Vec4(0.5, 0.4, 0.2, 0.3), 2.0), ReferenceStatus::kOk);
  EXPECT_FALSE(gen.planning());
  EXPECT_EQ(gen.target(), Vec4(0.5, 0.4, 0.2, 0.3));
  EXPECT_GT(gen.step(kDt).qd.norm(), 0.0);
}

}  // namespace
