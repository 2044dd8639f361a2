// Reference generator: limits are never exceeded, moves arrive at the given time, all
// joints arrive together, and a new set point mid-motion continues smoothly.
#include <gtest/gtest.h>

#include <cmath>

#include "boom_reference_limits.hpp"
#include "boomrt/control/reference_generator.hpp"

namespace {

using boomrt::VecN;
using boomrt::control::Quintic;
using boomrt::control::ReferenceGenerator;
using boomrt::control::ReferenceLimits;
using boomrt::control::ReferenceSample;
using boomrt::control::ReferenceStatus;

constexpr double kDt = 1e-3;
using Vec4 = VecN<double, 4>;

using boomrt::test::boom_limits;

// Every sample within the limits (tolerance for floating point only).
void expect_within(const ReferenceSample<double, 4>& s, const ReferenceLimits<double, 4>& l,
                   int tick) {
  for (int i = 0; i < 4; ++i) {
    ASSERT_LE(std::fabs(s.qd[i]), l.qd_max[i] * (1 + 1e-6)) << "joint " << i << " tick " << tick;
    ASSERT_LE(std::fabs(s.qdd[i]), l.qdd_max[i] * (1 + 1e-6)) << "joint " << i << " tick " << tick;
    ASSERT_GE(s.q[i], l.q_min[i] - 1e-9) << "joint " << i << " tick " << tick;
    ASSERT_LE(s.q[i], l.q_max[i] + 1e-9) << "joint " << i << " tick " << tick;
  }
}

TEST(Quintic, BoundaryConditions) {
  const Quintic<double> p = Quintic<double>::to_rest(0.3, -0.2, 0.7, 1.1, 2.5);
  EXPECT_NEAR(p.pos(0), 0.3, 1e-15);
  EXPECT_NEAR(p.vel(0), -0.2, 1e-15);
  EXPECT_NEAR(p.acc(0), 0.7, 1e-15);
  EXPECT_NEAR(p.pos(2.5), 1.1, 1e-12);
  EXPECT_NEAR(p.vel(2.5), 0.0, 1e-12);
  EXPECT_NEAR(p.acc(2.5), 0.0, 1e-12);
}

// extremes() against dense sampling.
TEST(Quintic, ExtremesMatchDenseSampling) {
  const double cases[][5] = {{0, 0, 0, 1, 2},       {0.3, -0.2, 0.7, 1.1, 2.5},
                             {0, 0.5, 0, 0.05, 1},  {1, -0.4, -0.3, -1, 3},
                             {0, 0.2, 0.3, 0.0, 0.8}};
  for (const auto& c : cases) {
    const Quintic<double> p = Quintic<double>::to_rest(c[0], c[1], c[2], c[3], c[4]);
    const auto e = boomrt::control::extremes(p, c[4]);
    double vmax = 0, amax = 0, qmin = 1e9, qmax = -1e9;
    for (int k = 0; k <= 200000; ++k) {
      const double t = c[4] * k / 200000.0;
      vmax = std::fmax(vmax, std::fabs(p.vel(t)));
      amax = std::fmax(amax, std::fabs(p.acc(t)));
      qmin = std::fmin(qmin, p.pos(t));
      qmax = std::fmax(qmax, p.pos(t));
    }
    EXPECT_NEAR(e.qd_abs_max, vmax, 1e-8);
    EXPECT_NEAR(e.qdd_abs_max, amax, 1e-8);
    EXPECT_NEAR(e.q_min, qmin, 1e-9);
    EXPECT_NEAR(e.q_max, qmax, 1e-9);
  }
}

// A move long enough for the limits arrives exactly at the requested time, all
// joints together: from rest every joint follows q0 + D s(t/T) with the same s.
TEST(ReferenceGenerator, ArrivesAtRequestedTimeSynchronised) {
  ReferenceGenerator<double, 4> gen;
  const auto lim = boom_limits();
  ASSERT_EQ(gen.configure(lim), boomrt::control::ReferenceConfigError::kOk);
  const Vec4 q0(0.0, 0.261799, 0.0, 0.0);
  const Vec4 q1(1.0472, 0.261799 + 0.3, 0.523599, 0.2);
  gen.reset(q0);
  ASSERT_EQ(gen.command(q1, 8.0), ReferenceStatus::kOk);
  EXPECT_DOUBLE_EQ(gen.duration_s(), 8.0);
  EXPECT_EQ(gen.counters().duration_stretched, 0U);
  int arrived_tick = -1;
  for (int k = 1; k <= 9000; ++k) {
    const auto& s = gen.step(kDt);
    expect_within(s, lim, k);
    const double progress0 = (s.q[0] - q0[0]) / (q1[0] - q0[0]);
    for (int i = 1; i < 4; ++i) {
      if (q1[i] == q0[i]) {
        EXPECT_EQ(s.q[i], q0[i]);
        continue;
      }
      EXPECT_NEAR((s.q[i] - q0[i]) / (q1[i] - q0[i]), progress0, 1e-9) << "tick " << k;
    }
    if (s.arrived && arrived_tick < 0) arrived_tick = k;
    if (k < 8000) {
      EXPECT_FALSE(s.arrived) << k;
    }
  }
  EXPECT_EQ(arrived_tick, 8000);
  EXPECT_EQ(gen.current().q, q1);
  EXPECT_EQ(gen.current().qd, Vec4::Zero());
}

// A requested time too short for the limits is stretched to the shortest time that
// keeps them; the binding limit is then reached (the stretch is tight).
TEST(ReferenceGenerator, StretchesToTheLimitsAndReachesThem) {
  ReferenceGenerator<double, 4> gen;
  const auto lim = boom_limits();
  ASSERT_EQ(gen.configure(lim), boomrt::control::ReferenceConfigError::kOk);
  const Vec4 q0(0.0, 0.261799, 0.0, 0.0);
  // Simulation 1's set point: 60 deg of turntable.
  const Vec4 q1(1.0472, 0.261799, 0.0, 0.0);
  gen.reset(q0);
  ASSERT_EQ(gen.command(q1, 0.5), ReferenceStatus::kOk);
  // qd bound 15/8 D / 0.3 = 6.545 s; qdd bound sqrt(5.7735 D / 0.3) = 4.49 s.
  EXPECT_NEAR(gen.duration_s(), 15.0 / 8.0 * 1.0472 / 0.3, 1e-5);
  EXPECT_EQ(gen.counters().duration_stretched, 1U);
  double vpeak = 0, apeak = 0;
  while (!gen.current().arrived || gen.elapsed_s() == 0.0) {
    const auto& s = gen.step(kDt);
    expect_within(s, lim, 0);
    vpeak = std::fmax(vpeak, std::fabs(s.qd[0]));
    apeak = std::fmax(apeak, std::fabs(s.qdd[0]));
    if (gen.elapsed_s() > 100) break;
  }
  EXPECT_NEAR(vpeak, 0.3, 0.3 * 1e-4);
  EXPECT_LT(apeak, 0.3);
}

// New set points mid-motion: the reference stays continuous (q, qd, qdd change by
// at most one tick's worth) and within every limit, over a grid of switch times and
// targets, including reversals. A refused replan leaves the move untouched.
TEST(ReferenceGenerator, ReplanMidMotionIsContinuousAndWithinLimits) {
  const auto lim = boom_limits();
  const Vec4 q0(0.0, 0.261799, 0.0, 0.0);
  const Vec4 q1(1.0472, 0.8, 0.9, 1.0);
  int accepted = 0, refused = 0;
  for (int switch_tick : {300, 1500, 3000, 5000, 6500}) {
    for (double frac : {-0.2, 0.3, 0.7, 1.0}) {
      ReferenceGenerator<double, 4> gen, twin;
      gen.configure(lim);
      twin.configure(lim);
      gen.reset(q0);
      twin.reset(q0);
      ASSERT_EQ(gen.command(q1, 1.0), ReferenceStatus::kOk);
      twin.command(q1, 1.0);
      ReferenceSample<double, 4> prev = gen.current();
      bool replanned = false, was_refused = false;
      for (int k = 1; k < 30000; ++k) {
        if (k == switch_tick) {
          Vec4 target;
          for (int i = 0; i < 4; ++i) {
            target[i] = std::fmin(std::fmax(q0[i] + frac * (q1[i] - q0[i]) + 0.05 * i, lim.q_min[i]),
                                  lim.q_max[i]);
          }
          const ReferenceStatus st = gen.command(target, 2.0);
          ASSERT_TRUE(st == ReferenceStatus::kOk || st == ReferenceStatus::kReplanInfeasible);
          replanned = st == ReferenceStatus::kOk;
          was_refused = !replanned;
          if (replanned) ++accepted; else ++refused;
        }
        const auto& s = gen.step(kDt);
        const auto& t = twin.step(kDt);
        expect_within(s, lim, k);
        for (int i = 0; i < 4; ++i) {
          ASSERT_LE(std::fabs(s.q[i] - prev.q[i]), lim.qd_max[i] * kDt * 1.001);
          ASSERT_LE(std::fabs(s.qd[i] - prev.qd[i]), lim.qdd_max[i] * kDt * 1.001);
        }
        if (was_refused) {
          ASSERT_EQ(s.q, t.q);
        }
        prev = s;
        if (s.arrived && k > switch_tick) break;
      }
      EXPECT_TRUE(gen.current().arrived);
      (void)replanned;
    }
  }
  EXPECT_GT(accepted, 10);
  RecordProperty("replans_accepted", accepted);
  RecordProperty("replans_refused", refused);
}

TEST(ReferenceGenerator, BadCommandsAreRefusedAndCounted) {
  ReferenceGenerator<double, 4> gen;
  auto lim = boom_limits();
  ASSERT_EQ(gen.configure(lim), boomrt::control::ReferenceConfigError::kOk);
  gen.reset(Vec4(0.0, 0.3, 0.0, 0.0));
  EXPECT_EQ(gen.command(Vec4(0.0, 2.0, 0.0, 0.0), 3.0), ReferenceStatus::kTargetOutOfRange);
  EXPECT_EQ(gen.command(Vec4(std::nan(""), 0.3, 0.0, 0.0), 3.0), ReferenceStatus::kTargetNonFinite);
  EXPECT_EQ(gen.command(Vec4(0.1, 0.3, 0.0, 0.0), -1.0), ReferenceStatus::kBadDuration);
  EXPECT_EQ(gen.counters().refused_out_of_range, 1U);
  EXPECT_EQ(gen.counters().refused_non_finite, 1U);
  EXPECT_EQ(gen.counters().refused_bad_duration, 1U);
  EXPECT_EQ(gen.counters().moves_planned, 0U);
  ReferenceStatus st = ReferenceStatus::kOk;
  gen.step(-kDt, 1.0, &st);
  EXPECT_EQ(st, ReferenceStatus::kBadDt);
  gen.step(kDt, 1.5, &st);
  EXPECT_EQ(st, ReferenceStatus::kBadDt);
  EXPECT_EQ(gen.current().q, Vec4(0.0, 0.3, 0.0, 0.0));
  lim.q_min[2] = 2.0;
  EXPECT_EQ(gen.configure(lim), boomrt::control::ReferenceConfigError::kLimitsReversed);
  lim = boom_limits();
  lim.qd_max[1] = 0.0;
  EXPECT_EQ(gen.configure(lim), boomrt::control::ReferenceConfigError::kRateLimitNotPositive);
}

// Slowing by time scaling (envelope protection): time_scale s advances the path by
// s * dt and scales qd by s and qdd by s^2.
TEST(ReferenceGenerator, TimeScalingScalesVelocity) {
  ReferenceGenerator<double, 4> a, b;
  a.configure(boom_limits());
  b.configure(boom_limits());
  a.reset(Vec4::Zero());
  b.reset(Vec4::Zero());
  a.command(Vec4(1.0, 0.5, 0.5, 0.5), 10.0);
  b.command(Vec4(1.0, 0.5, 0.5, 0.5), 10.0);
  for (int k = 0; k < 2000; ++k) a.step(kDt);
  for (int k = 0; k < 4000; ++k) b.step(kDt, 0.5);
  EXPECT_NEAR((a.current().q - b.current().q).norm(), 0.0, 1e-12);
  EXPECT_NEAR((0.5 * a.current().qd - b.current().qd).norm(), 0.0, 1e-12);
  EXPECT_NEAR((0.25 * a.current().qdd - b.current().qdd).norm(), 0.0, 1e-12);
  EXPECT_GT(a.current().qd.norm(), 0.1);
  // Stopped (s = 0): the reference holds still.
  const Vec4 held = b.step(kDt, 0.0).q;
  EXPECT_EQ(b.step(kDt, 0.0).q, held);
  EXPECT_EQ(b.current().qd, Vec4::Zero());
}

// Commanding the current position at rest with no duration is a zero-length move.
TEST(ReferenceGenerator, ZeroLengthMove) {
  ReferenceGenerator<double, 4> gen;
  gen.configure(boom_limits());
  const Vec4 q(0.1, 0.2, 0.3, 0.4);
  gen.reset(q);
  EXPECT_EQ(gen.command(q, 0.0), ReferenceStatus::kOk);
  const auto& s = gen.step(kDt);
  EXPECT_TRUE(s.arrived);
  EXPECT_EQ(s.q, q);
  EXPECT_EQ(s.qd, Vec4::Zero());
}

// Single precision, 5 joints (the default boom on an FPU-only-float ECU): limits hold
// and the move arrives at the requested time within one tick.
TEST(ReferenceGenerator, FloatFiveJoints) {
  using Vec5f = VecN<float, 5>;
  ReferenceGenerator<float, 5> gen;
  ReferenceLimits<float, 5> lim;
  lim.q_min << -0.26f, 0.0f, -0.23f, 0.0f, 0.0f;
  lim.q_max << 6.45f, 1.57f, 1.39f, 1.2f, 1.32f;
  lim.qd_max << 0.3f, 0.2f, 0.25f, 0.3f, 0.4f;
  lim.qdd_max << 0.3f, 0.2f, 0.3f, 0.3f, 0.5f;
  ASSERT_EQ(gen.configure(lim), boomrt::control::ReferenceConfigError::kOk);
  gen.reset(Vec5f(0.0f, 0.26f, 0.0f, 0.0f, 0.0f));
  const Vec5f target(1.0472f, 0.5f, 0.52f, 1.0f, 0.3f);
  ASSERT_EQ(gen.command(target, 8.0f), ReferenceStatus::kOk);
  int k = 0;
  while (!gen.step(1e-3f).arrived && k < 20000) {
    ++k;
    const auto& s = gen.current();
    for (int i = 0; i < 5; ++i) {
      ASSERT_LE(std::fabs(s.qd[i]), lim.qd_max[i] * 1.0001f);
      ASSERT_LE(std::fabs(s.qdd[i]), lim.qdd_max[i] * 1.0001f);
    }
  }
  EXPECT_NEAR(k + 1, 8000, 1);
  EXPECT_EQ(gen.current().q, target);
  // Mid-motion replan in float.
  gen.command(Vec5f(0.0f, 0.26f, 0.0f, 0.0f, 0.0f), 4.0f);
  for (int j = 0; j < 1000; ++j) gen.step(1e-3f);
  EXPECT_EQ(gen.command(Vec5f(0.5f, 0.4f, 0.2f, 0.6f, 0.2f), 1.0f), ReferenceStatus::kOk);
  while (!gen.step(1e-3f).arrived) {
    const auto& s = gen.current();
    for (int i = 0; i < 5; ++i) {
      ASSERT_LE(std::fabs(s.qd[i]), lim.qd_max[i] * 1.001f);
      ASSERT_LE(std::fabs(s.qdd[i]), lim.qdd_max[i] * 1.001f);
    }
  }
}

}  // namespace
