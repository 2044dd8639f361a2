// Payload estimator on the default machine (config/f450_boom.toml): the regressor
// against the full RNE, convergence with exact and noisy efforts, the motion gate,
// tracking a payload change, and no allocation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "boomrt/control/payload_estimator.hpp"
#include "boomrt/dynamics/boom.hpp"
#include "boomrt/dynamics/payload_regressor.hpp"
#include "boomrt/machine_file/machine_config.hpp"
#include "shipped_machines.hpp"

namespace boomrt::test {
namespace {

using control::PayloadEstimator;
using control::PayloadEstimatorConfig;
using control::PayloadStatus;
using Vec5 = VecN<double, 5>;
constexpr int kN = 5;
constexpr double kRate = 100.0;  // updates per second

const ModelParams<double, kN>& machine_params() {
  static const ModelParams<double, kN> params = test::default_boom_params();
  return params;
}

Model<double, kN> model_with(double mass_kg, const Vec3<double>& offset = Vec3<double>::Zero()) {
  ModelParams<double, kN> p = machine_params();
  p.payload.mass_kg = mass_kg;
  p.payload.offset_m = offset;
  Model<double, kN> m;
  EXPECT_TRUE(build_model(p, m).ok());
  return m;
}

// Three poses: reaching out low, up high and slewed, folded with the bucket tilted.
Vec5 pose(int k) {
  Vec5 q;
  if (k == 0) q << 0.3, 0.5, 0.2, 0.6, 0.4;
  if (k == 1) q << 1.2, 1.2, 0.8, 1.0, 0.1;
  if (k == 2) q << 2.5, 0.15, -0.1, 0.2, 1.0;
  return q;
}

// The standard deviation of each joint's measured effort in these tests: 1 % of the
// joint's static effort with the payload, at least 20 N m (or N).
Vec5 effort_sigma(const Model<double, kN>& truth, const Vec5& q, double fraction = 0.01) {
  Data<double, kN> d;
  const Vec5 g = gravity_torques(truth, d, q);
  return (fraction * g.cwiseAbs()).cwiseMax(Vec5::Constant(20.0));
}

Vec5 efforts(const Model<double, kN>& truth, const Vec5& q, const Vec5& qd, const Vec5& qdd) {
  Data<double, kN> d;
  return rnea(truth, d, q, qd, qdd, BaseMotion<double>::fixed(truth.gravity_mps2));
}

TEST(PayloadRegressor, MatchesFullRneaAtRandomStates) {
  const Model<double, kN> empty = model_with(0.0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Data<double, kN> d;
  PayloadRegressor<double, kN> Y;
  double worst = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const double m = 500.0 * (0.5 + 0.5 * unit(rng));
    const Vec3<double> r(0.5 * unit(rng), 0.5 * unit(rng), 0.5 * unit(rng));
    const Model<double, kN> full = model_with(m, r);
    Vec5 q, qd, qdd;
    for (int i = 0; i < kN; ++i) {
      q[i] = empty.q_min[static_cast<std::size_t>(i)] +
             (0.5 + 0.5 * unit(rng)) * (empty.q_max[static_cast<std::size_t>(i)] - empty.q_min[static_cast<std::size_t>(i)]);
      qd[i] = 1.0 * unit(rng);
      qdd[i] = 2.0 * unit(rng);
    }
    // A moving, turning base on a slope for half the trials.
    BaseMotion<double> base = BaseMotion<double>::fixed(empty.gravity_mps2);
    if (trial % 2 == 1) {
      base.omega_radps = Vec3<double>(0.1 * unit(rng), 0.1 * unit(rng), 0.2 * unit(rng));
      base.omega_dot_radps2 = Vec3<double>(0.3 * unit(rng), 0.3 * unit(rng), 0.3 * unit(rng));
      base.accel_mps2 = Vec3<double>(2.0 * unit(rng), 2.0 * unit(rng), 1.0 * unit(rng));
      base.gravity_mps2 = gravity_in_frame0(empty.gravity_mps2, 0.1 * unit(rng), 0.1 * unit(rng), 0.0);
    }
    const Vec5 tau_full = rnea(full, d, q, qd, qdd, base);
    const Vec5 tau_0 = rnea(empty, d, q, qd, qdd, base);
    payload_regressor(empty, d, q, qd, qdd, base, Y);
    const Vec5 predicted = tau_0 + Y * point_payload_parameters(m, r);
    const double err = (tau_full - predicted).cwiseAbs().maxCoeff() / tau_full.cwiseAbs().maxCoeff();
    worst = std::max(worst, err);
    // The estimator's tau_0: the full model's RNE less its own payload.
    const Vec5 tau_0_from_full = tau_full - Y * point_payload_parameters(m, r);
    EXPECT_LT((tau_0_from_full - tau_0).cwiseAbs().maxCoeff() / tau_full.cwiseAbs().maxCoeff(), 1e-9);
  }
  EXPECT_LT(worst, 1e-9);
}

PayloadEstimatorConfig<double, kN> config_for(const Vec5& sigma) {
  PayloadEstimatorConfig<double, kN> c;
  c.effort_sigma = sigma;
  return c;
}

TEST(PayloadEstimator, ConvergesWithExactEfforts) {
  const Model<double, kN> nominal = model_with(159.0);  // the file's payload
  for (int k = 0; k < 3; ++k) {
    for (double m : {0.0, 80.0, 159.0, 300.0, 450.0}) {
      const Model<double, kN> truth = model_with(m);
      const Vec5 q = pose(k);
      PayloadEstimator<double, kN> est;
      ASSERT_EQ(est.configure(config_for(effort_sigma(truth, q))), control::PayloadConfigError::kOk);
      const Vec5 tau = efforts(truth, q, Vec5::Zero(), Vec5::Zero());
      Data<double, kN> d;
      for (int n = 0; n < 20; ++n) est.update(nominal, d, q, Vec5::Zero(), Vec5::Zero(), tau);
      EXPECT_NEAR(est.report().mass_kg, m, 0.1) << "pose " << k;
      EXPECT_EQ(est.counters().updates, 20U);
    }
  }
}

struct NoisyRun {
  double error_kg = 0;
  double sigma_kg = 0;
  bool valid = false;
};

// `updates` updates at rest at pose k, white noise and a per-run constant bias (seeded).
NoisyRun noisy_run(int k, double m, unsigned seed, int updates, double bias_fraction = 0.005) {
  const Model<double, kN> nominal = model_with(159.0);
  const Model<double, kN> truth = model_with(m);
  const Vec5 q = pose(k);
  const Vec5 sigma = effort_sigma(truth, q);
  const Vec5 bias_sigma = effort_sigma(truth, q, bias_fraction);
  PayloadEstimatorConfig<double, kN> c = config_for(sigma);
  c.effort_bias_sigma = bias_sigma;
  PayloadEstimator<double, kN> est;
  EXPECT_EQ(est.configure(c), control::PayloadConfigError::kOk);
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  Vec5 bias;
  for (int i = 0; i < kN; ++i) bias[i] = bias_sigma[i] * gauss(rng);
  const Vec5 tau = efforts(truth, q, Vec5::Zero(), Vec5::Zero());
  Data<double, kN> d;
  for (int n = 0; n < updates; ++n) {
    Vec5 noise;
    for (int i = 0; i < kN; ++i) noise[i] = sigma[i] * gauss(rng);
    est.update(nominal, d, q, Vec5::Zero(), Vec5::Zero(), Vec5(tau + bias + noise));
  }
  return {est.report().mass_kg - m, est.report().mass_sigma_kg, est.report().valid};
}

// One cell of the accuracy table over many seeds.
struct Cell {
  double rms = 0, worst = 0, p95 = 0, mean_sigma = 0;
  int valid = 0;
};
Cell noisy_cell(int k, double m, double bias_fraction, int seeds) {
  Cell c;
  std::vector<double> errors;
  for (int s = 0; s < seeds; ++s) {
    const NoisyRun r = noisy_run(k, m, 1000U * static_cast<unsigned>(k) + static_cast<unsigned>(s),
                                 static_cast<int>(kRate), bias_fraction);
    c.rms += r.error_kg * r.error_kg;
    errors.push_back(std::fabs(r.error_kg));
    c.mean_sigma += r.sigma_kg;
    c.valid += r.valid ? 1 : 0;
  }
  std::sort(errors.begin(), errors.end());
  c.rms = std::sqrt(c.rms / seeds);
  c.worst = errors.back();
  c.p95 = errors[static_cast<std::size_t>(0.95 * seeds)];
  c.mean_sigma /= seeds;
  return c;
}

TEST(PayloadEstimator, NoisyEffortsAtRestAccuracyTable) {
  // 1 s at 100 Hz at rest; white noise of 1 % of each joint's static effort, and a
  // constant bias drawn per run (0, 0.2 %, 0.5 %). Over 200 seeds per cell: the
  // reported sigma within a factor 2 of the empirical RMS error, every run valid.
  // Up to 0.2 % bias, 95 % of the runs are within max(3 kg, 2 %): the weighted least
  // squares error after 100 samples is about 1-2.5 kg RMS here, so a bound on every
  // run would be a 2-3 sigma bound. A 0.5 % bias adds an error no averaging removes
  // (it is in the reported sigma).
  constexpr int kSeeds = 200;
  std::printf("bias  pose  payload[kg]  rms error[kg]  95%% |error|[kg]  max |error|[kg]  mean sigma[kg]  valid\n");
  for (double bias : {0.0, 0.002, 0.005}) {
    for (int k = 0; k < 3; ++k) {
      for (double m : {0.0, 80.0, 159.0, 300.0, 450.0}) {
        const Cell c = noisy_cell(k, m, bias, kSeeds);
        std::printf("%4.1f%%  %4d  %11.0f  %13.3f  %15.3f  %15.3f  %14.3f  %d/%d\n", 100 * bias, k, m, c.rms, c.p95,
                    c.worst, c.mean_sigma, c.valid, kSeeds);
        const double bound = std::max(3.0, 0.02 * m);
        if (bias < 0.003) {
          EXPECT_LT(c.p95, bound) << "pose " << k << " payload " << m;
        }
        EXPECT_LT(c.mean_sigma, 2.0 * c.rms) << "pose " << k << " payload " << m;
        EXPECT_GT(c.mean_sigma, 0.5 * c.rms) << "pose " << k << " payload " << m;
        EXPECT_EQ(c.valid, kSeeds);
      }
    }
  }
}

TEST(PayloadEstimator, OffsetAlongToolXWhereObservable) {
  const Model<double, kN> nominal = model_with(159.0);
  const Vec3<double> r(0.4, 0.0, 0.0);
  const Model<double, kN> truth = model_with(300.0, r);
  PayloadEstimatorConfig<double, kN> c = config_for(effort_sigma(truth, pose(0)));
  c.estimate_offset_x = true;
  Data<double, kN> d;
  {
    PayloadEstimator<double, kN> est;
    ASSERT_EQ(est.configure(c), control::PayloadConfigError::kOk);
    const Vec5 tau = efforts(truth, pose(0), Vec5::Zero(), Vec5::Zero());
    for (int n = 0; n < 20; ++n) est.update(nominal, d, pose(0), Vec5::Zero(), Vec5::Zero(), tau);
    EXPECT_TRUE(est.report().offset_estimated);
    EXPECT_NEAR(est.report().mass_kg, 300.0, 0.1);
    EXPECT_NEAR(est.report().offset_m.x(), 0.4, 0.005);
  }
  {
    // The tool's x axis vertical (elevations q2 + q3 + q5 = pi/2): an offset along it
    // moves no joint's gravity effort, so only the mass is estimated.
    Vec5 q;
    q << 0.3, 0.8, 0.5, 0.6, 0.5 * M_PI - 1.3;
    PayloadEstimator<double, kN> est;
    ASSERT_EQ(est.configure(c), control::PayloadConfigError::kOk);
    const Vec5 tau = efforts(truth, q, Vec5::Zero(), Vec5::Zero());
    for (int n = 0; n < 20; ++n) est.update(nominal, d, q, Vec5::Zero(), Vec5::Zero(), tau);
    EXPECT_FALSE(est.report().offset_estimated);
    EXPECT_DOUBLE_EQ(est.report().offset_m.x(), 0.0);
    EXPECT_NEAR(est.report().mass_kg, 300.0, 0.1);  // the offset along a vertical axis is no bias
  }
}

TEST(PayloadEstimator, MotionGate) {
  const Model<double, kN> nominal = model_with(159.0);
  const Model<double, kN> truth = model_with(300.0);
  const Vec5 q0 = pose(0);
  PayloadEstimator<double, kN> est;
  ASSERT_EQ(est.configure(config_for(effort_sigma(truth, q0))), control::PayloadConfigError::kOk);
  Data<double, kN> d;
  // Fast: a 0.3 rad/s slew of the lower boom. Nothing updates.
  for (int n = 0; n < 100; ++n) {
    const double t = n / kRate;
    Vec5 q = q0, qd = Vec5::Zero();
    q[1] += 0.3 * t;
    qd[1] = 0.3;
    const auto& rep = est.update(nominal, d, q, qd, Vec5::Zero(), efforts(truth, q, qd, Vec5::Zero()));
    EXPECT_EQ(rep.status, PayloadStatus::kSkippedMotion);
  }
  EXPECT_EQ(est.counters().updates, 0U);
  EXPECT_EQ(est.counters().skipped_motion, 100U);
  EXPECT_DOUBLE_EQ(est.report().mass_kg, 0.0);  // the prior
  // Slow: every joint oscillating just inside the gate (|qd| 0.048, |qdd| 0.192):
  // updates, and unbiased because qd and qdd go through RNE. Fed as if at rest, the
  // same efforts give kilograms of error.
  PayloadEstimator<double, kN> at_rest;
  ASSERT_EQ(at_rest.configure(config_for(effort_sigma(truth, q0))), control::PayloadConfigError::kOk);
  double worst = 0, worst_static = 0;
  for (int n = 0; n < 1000; ++n) {
    const double t = n / kRate;
    const double w = 4.0, a = 0.012;
    const Vec5 q = q0 + Vec5::Constant(a * std::sin(w * t));
    const Vec5 qd = Vec5::Constant(a * w * std::cos(w * t));
    const Vec5 qdd = Vec5::Constant(-a * w * w * std::sin(w * t));
    const Vec5 tau = efforts(truth, q, qd, qdd);
    const auto& rep = est.update(nominal, d, q, qd, qdd, tau);
    EXPECT_NE(rep.status, PayloadStatus::kSkippedMotion);
    at_rest.update(nominal, d, q, Vec5::Zero(), Vec5::Zero(), tau);
    if (n >= 10) {
      worst = std::max(worst, std::fabs(rep.mass_kg - 300.0));
      worst_static = std::max(worst_static, std::fabs(at_rest.report().mass_kg - 300.0));
    }
  }
  EXPECT_EQ(est.counters().updates, 1000U);
  EXPECT_LT(worst, 0.05);
  EXPECT_GT(worst_static, 1.0);
}

TEST(PayloadEstimator, TracksPayloadChange) {
  const Model<double, kN> nominal = model_with(159.0);
  const Model<double, kN> before = model_with(159.0);
  const Model<double, kN> after = model_with(300.0);
  const Vec5 q = pose(1);
  const Vec5 sigma = effort_sigma(after, q);
  Data<double, kN> d;
  // Forgetting alone (change detection off), exact efforts: the error decays as
  // lambda^n, 141 kg * 0.995^n: below 1 kg 10 s (1000 updates) after the change.
  {
    PayloadEstimatorConfig<double, kN> c = config_for(sigma);
    c.change_threshold_sigma = 0.0;
    PayloadEstimator<double, kN> est;
    ASSERT_EQ(est.configure(c), control::PayloadConfigError::kOk);
    for (int n = 0; n < 500; ++n) est.update(nominal, d, q, Vec5::Zero(), Vec5::Zero(), efforts(before, q, Vec5::Zero(), Vec5::Zero()));
    EXPECT_NEAR(est.report().mass_kg, 159.0, 0.01);
    const Vec5 tau = efforts(after, q, Vec5::Zero(), Vec5::Zero());
    for (int n = 0; n < 1000; ++n) est.update(nominal, d, q, Vec5::Zero(), Vec5::Zero(), tau);
    EXPECT_NEAR(est.report().mass_kg, 300.0, 1.0);
    EXPECT_EQ(est.counters().restarts, 0U);
  }
  // With change detection (the default), noisy efforts: within 3 kg 1 s after.
  {
    PayloadEstimatorConfig<double, kN> c = config_for(sigma);
    PayloadEstimator<double, kN> est;
    ASSERT_EQ(est.configure(c), control::PayloadConfigError::kOk);
    std::mt19937 rng(11);
    std::normal_distribution<double> gauss(0.0, 1.0);
    auto noisy = [&](const Vec5& tau) {
      Vec5 t = tau;
      for (int i = 0; i < kN; ++i) t[i] += sigma[i] * gauss(rng);
      return t;
    };
    const Vec5 tau_before = efforts(before, q, Vec5::Zero(), Vec5::Zero());
    const Vec5 tau_after = efforts(after, q, Vec5::Zero(), Vec5::Zero());
    for (int n = 0; n < 500; ++n) est.update(nominal, d, q, Vec5::Zero(), Vec5::Zero(), noisy(tau_before));
    EXPECT_NEAR(est.report().mass_kg, 159.0, 3.0);
    EXPECT_EQ(est.counters().restarts, 0U);
    for (int n = 0; n < 100; ++n) est.update(nominal, d, q, Vec5::Zero(), Vec5::Zero(), noisy(tau_after));
    EXPECT_NEAR(est.report().mass_kg, 300.0, 3.0);
    EXPECT_EQ(est.counters().restarts, 1U);
    EXPECT_TRUE(est.report().valid);
  }
}

TEST(PayloadEstimator, NonFiniteInputRefused) {
  const Model<double, kN> nominal = model_with(159.0);
  const Vec5 q = pose(0);
  PayloadEstimator<double, kN> est;
  ASSERT_EQ(est.configure(config_for(effort_sigma(nominal, q))), control::PayloadConfigError::kOk);
  Data<double, kN> d;
  const Vec5 tau = efforts(nominal, q, Vec5::Zero(), Vec5::Zero());
  for (int n = 0; n < 10; ++n) est.update(nominal, d, q, Vec5::Zero(), Vec5::Zero(), tau);
  Vec5 bad = tau;
  bad[2] = std::nan("");
  const auto& rep = est.update(nominal, d, q, Vec5::Zero(), Vec5::Zero(), bad);
  EXPECT_EQ(rep.status, PayloadStatus::kNonFiniteInput);
  EXPECT_EQ(est.counters().non_finite_input, 1U);
  EXPECT_EQ(est.counters().updates, 10U);
  EXPECT_NEAR(rep.mass_kg, 159.0, 0.1);
  EXPECT_TRUE(std::isfinite(rep.mass_sigma_kg));
}

TEST(PayloadEstimator, ConfigValidation) {
  PayloadEstimatorConfig<double, kN> c;
  EXPECT_EQ(control::validate(c), control::PayloadConfigError::kOk);
  PayloadEstimator<double, kN> est;
  c.forgetting = 1.5;
  EXPECT_EQ(est.configure(c), control::PayloadConfigError::kForgettingOutOfRange);
  c = {};
  c.effort_sigma[3] = 0.0;
  EXPECT_EQ(control::validate(c), control::PayloadConfigError::kEffortSigmaNotPositive);
  c = {};
  c.qdd_max[0] = std::nan("");
  EXPECT_EQ(control::validate(c), control::PayloadConfigError::kMotionBoundNotPositive);
  c = {};
  c.min_effective_updates = 250.0;  // more than 1 / (1 - 0.995) = 200 can ever count
  EXPECT_EQ(control::validate(c), control::PayloadConfigError::kValidityBoundsInvalid);
  c = {};
  c.change_confirm_updates = 0;
  EXPECT_EQ(control::validate(c), control::PayloadConfigError::kChangeDetectionInvalid);
  c = {};
  c.min_offset_observability = 1.0;
  EXPECT_EQ(control::validate(c), control::PayloadConfigError::kOffsetBoundsInvalid);
  EXPECT_EQ(est.config().forgetting, 0.995);  // refused configs kept the previous one
}

TEST(PayloadEstimator, NoAllocation) {
  const Model<double, kN> nominal = model_with(159.0);
  const Vec5 q0 = pose(2);
  PayloadEstimatorConfig<double, kN> c = config_for(effort_sigma(nominal, q0));
  c.estimate_offset_x = true;
  PayloadEstimator<double, kN> est;
  ASSERT_EQ(est.configure(c), control::PayloadConfigError::kOk);
  Data<double, kN> d;
  double checksum = 0;
  std::size_t allocations = 0;
  {
    AllocationScope scope;
    for (int n = 0; n < 10000; ++n) {
      Vec5 q = q0 + Vec5::Constant(0.1 * std::sin(n * 1e-3));
      Vec5 qd = Vec5::Constant((n / 500) % 2 == 0 ? 0.0 : 0.2);  // at rest and moving in turns
      Vec5 tau = Vec5::Constant(1000.0 + n);
      if (n % 997 == 0) tau[1] = std::nan("");
      checksum += est.update(nominal, d, q, qd, Vec5::Zero(), tau).mass_kg;
    }
    allocations = scope.allocations();
  }
  EXPECT_EQ(allocations, 0U);
  EXPECT_TRUE(std::isfinite(checksum));
}

}  // namespace
}  // namespace boomrt::test
