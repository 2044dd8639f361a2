// Encoder models: quantisation, seeded Gaussian noise, latency in periods, and the
// generators under them against published reference outputs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "boomrt/sim/deterministic_rng.hpp"
#include "boomrt/sim/joint_sensors.hpp"

namespace {

using boomrt::sim::GaussianSource;
using boomrt::sim::JointSensors;
using boomrt::sim::SensorConfig;
using boomrt::sim::SensorConfigError;
using boomrt::sim::SplitMix64;
using Vec5 = boomrt::VecN<double, 5>;

TEST(DeterministicRng, SplitMix64MatchesPublishedOutputs) {
  // SplitMix64 from seed 1234567 (Rosetta Code "Pseudo-random numbers/Splitmix64",
  // equal to Java's SplittableRandom mixing).
  SplitMix64 g(1234567);
  EXPECT_EQ(g.next(), 6457827717110365317ULL);
  EXPECT_EQ(g.next(), 3203168211198807973ULL);
  EXPECT_EQ(g.next(), 9817491932198370423ULL);
  EXPECT_EQ(g.next(), 4593380528125082431ULL);
  EXPECT_EQ(g.next(), 16408922859458223821ULL);
}

TEST(DeterministicRng, GaussianMomentsAndOneSigmaMass) {
  GaussianSource g(42);
  constexpr int kSamples = 200000;
  double sum = 0, sum2 = 0, sum4 = 0;
  int within1 = 0;
  for (int i = 0; i < kSamples; ++i) {
    const double x = g.next();
    sum += x;
    sum2 += x * x;
    sum4 += x * x * x * x;
    if (std::fabs(x) < 1.0) ++within1;
  }
  const double n = kSamples;
  // 5-sigma bounds of the estimators for a standard normal.
  EXPECT_NEAR(sum / n, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(sum2 / n, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(sum4 / n, 3.0, 5.0 * std::sqrt(96.0 / n));  // Var(x^4) = 105 - 9
  const double p = 0.6826894921370859;                  // P(|x| < 1) = erf(1/sqrt 2)
  EXPECT_NEAR(within1 / n, p, 5.0 * std::sqrt(p * (1 - p) / n));
}

TEST(JointSensors, QuantisationErrorIsAtMostHalfAStep) {
  SensorConfig<5> c;
  c.quantum = {6.283185307179586 / 131072.0, 1e-4, 3e-4, 1e-3, 0.01};  // 17-bit encoder, ..., 1 mm, 0.01
  JointSensors<5> s;
  ASSERT_TRUE(s.configure(c));
  s.reset(Vec5::Zero());
  double worst_ratio = 0;
  for (int k = 0; k < 5000; ++k) {
    Vec5 q;
    for (int i = 0; i < 5; ++i) q[i] = -2.0 + 0.000731 * k * (i + 1) + 0.1 * std::sin(0.37 * k + i);
    const Vec5 m = s.measure(q);
    for (int i = 0; i < 5; ++i) {
      const double step = c.quantum[static_cast<std::size_t>(i)];
      const double err = std::fabs(m[i] - q[i]);
      ASSERT_LE(err, 0.5 * step * (1 + 1e-9)) << "joint " << i << " at " << q[i];
      // The reading lies on the encoder's grid.
      EXPECT_NEAR(m[i] / step, std::round(m[i] / step), 1e-6);
      worst_ratio = std::fmax(worst_ratio, err / step);
    }
  }
  EXPECT_GT(worst_ratio, 0.45) << "the sweep reaches close to the half-step bound";
}

TEST(JointSensors, NoiseHasTheConfiguredMeanAndStd) {
  SensorConfig<5> c;
  c.noise_std = {1e-4, 2e-4, 5e-4, 1e-3, 0.0};
  c.seed = 7;
  JointSensors<5> s;
  ASSERT_TRUE(s.configure(c));
  Vec5 q;
  q << 1.0, 0.26, -0.1, 0.5, 0.3;
  s.reset(q);
  constexpr int kSamples = 20000;
  Vec5 sum = Vec5::Zero(), sum2 = Vec5::Zero();
  for (int k = 0; k < kSamples; ++k) {
    const Vec5 e = s.measure(q) - q;
    sum += e;
    sum2 += e.cwiseProduct(e);
  }
  const double n = kSamples;
  for (int i = 0; i < 4; ++i) {
    const double sd = c.noise_std[static_cast<std::size_t>(i)];
    const double mean = sum[i] / n;
    const double var = sum2[i] / n - mean * mean;
    EXPECT_NEAR(mean, 0.0, 4.0 * sd / std::sqrt(n)) << "joint " << i;
    // Std of the sample std is about sd / sqrt(2n): 4 of those.
    EXPECT_NEAR(std::sqrt(var), sd, 4.0 * sd / std::sqrt(2.0 * n)) << "joint " << i;
  }
  EXPECT_EQ(sum2[4], 0.0) << "joint 4 has no noise";
}

TEST(JointSensors, LatencyDelaysByExactlyKPeriods) {
  for (int lag : {0, 1, 3, 64}) {
    SensorConfig<5> c;
    c.latency_periods = lag;
    JointSensors<5> s;
    ASSERT_TRUE(s.configure(c));
    Vec5 q0 = Vec5::Constant(-1.0);
    s.reset(q0);
    Vec5 inputs[200];
    for (int k = 0; k < 200; ++k) {
      for (int i = 0; i < 5; ++i) inputs[k][i] = 0.001 * k + 10.0 * i;
      const Vec5 m = s.measure(inputs[k]);
      const Vec5& expected = k < lag ? q0 : inputs[k - lag];
      for (int i = 0; i < 5; ++i) {
        ASSERT_EQ(m[i], expected[i]) << "lag " << lag << " period " << k << " joint " << i;
      }
    }
  }
}

TEST(JointSensors, SameSeedSameSequenceOtherSeedOther) {
  SensorConfig<5> c;
  c.noise_std = {1e-3, 1e-3, 1e-3, 1e-3, 1e-3};
  c.quantum = {1e-5, 1e-5, 1e-5, 1e-5, 1e-5};
  c.latency_periods = 2;
  c.seed = 99;
  JointSensors<5> a, b, other;
  ASSERT_TRUE(a.configure(c));
  ASSERT_TRUE(b.configure(c));
  c.seed = 100;
  ASSERT_TRUE(other.configure(c));
  a.reset(Vec5::Zero());
  b.reset(Vec5::Zero());
  other.reset(Vec5::Zero());
  int differ = 0;
  Vec5 first_run[50];
  for (int k = 0; k < 50; ++k) {
    Vec5 q = Vec5::Constant(0.01 * k);
    const Vec5 ma = a.measure(q), mb = b.measure(q), mo = other.measure(q);
    first_run[k] = ma;
    for (int i = 0; i < 5; ++i) {
      ASSERT_EQ(ma[i], mb[i]);
      if (ma[i] != mo[i]) ++differ;
    }
  }
  EXPECT_GT(differ, 200) << "another seed gives another sequence";
  // reset() restarts the sequence from the seed.
  a.reset(Vec5::Zero());
  for (int k = 0; k < 50; ++k) {
    const Vec5 m = a.measure(Vec5::Constant(0.01 * k));
    for (int i = 0; i < 5; ++i) ASSERT_EQ(m[i], first_run[k][i]);
  }
}

TEST(JointSensors, BadConfigurationIsRefusedAndNamed) {
  JointSensors<5> s;
  SensorConfig<5> c;
  int joint = -1;
  c.quantum[2] = -1e-3;
  EXPECT_EQ(boomrt::sim::check_sensor_config(c, joint), SensorConfigError::kQuantum);
  EXPECT_EQ(joint, 2);
  EXPECT_FALSE(s.configure(c));
  c.quantum[2] = 0;
  c.noise_std[4] = std::nan("");
  EXPECT_EQ(boomrt::sim::check_sensor_config(c, joint), SensorConfigError::kNoiseStd);
  EXPECT_EQ(joint, 4);
  c.noise_std[4] = 0;
  c.latency_periods = 65;
  EXPECT_EQ(boomrt::sim::check_sensor_config(c, joint), SensorConfigError::kLatency);
  c.latency_periods = -1;
  EXPECT_FALSE(s.configure(c));
  EXPECT_STREQ(boomrt::sim::to_string(SensorConfigError::kLatency), "latency_periods must be 0..64");
  // Refused: the old (default) configuration stays, readings pass through unchanged.
  Vec5 q;
  q << 0.123456789, 1, 2, 3, 4;
  s.reset(q);
  EXPECT_EQ(s.measure(q), q);
}

}  // namespace
