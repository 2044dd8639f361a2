// The 7-DOF ride model in time: linearised frequencies against closed forms,
// settling to the quasi-static answer, energy without dampers, lift-off, no heap.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "alloc_counter.hpp"
#include "boomrt/truck/truck.hpp"
#include "truck_test_util.hpp"

namespace bt = boomrt::truck;
using boomrt::Vec3;
using boomrt::Wrench;

namespace {

constexpr double kG = 9.80665;
using Mat7 = Eigen::Matrix<double, 7, 7>;
using Vec7 = Eigen::Matrix<double, 7, 1>;

double& coordinate(bt::TruckState<double>& s, int k) {
  switch (k) {
    case 0: return s.heave_m;
    case 1: return s.roll_rad;
    case 2: return s.pitch_rad;
    default: return s.wheel_m[static_cast<std::size_t>(k - 3)];
  }
}

Vec7 accel7(const bt::TruckModel<double>& m, const bt::TruckState<double>& s,
            const bt::TruckInputs<double>& in) {
  Vec3<double> body;
  bt::Corners<double> wheel;
  bt::WheelLoads<double> loads;
  bt::accelerations(m, s, in, bt::body_generalised_forces(m, in.cg_wrench, in.gravity_mps2), body,
                    wheel, loads);
  Vec7 a;
  a << body, wheel[0], wheel[1], wheel[2], wheel[3];
  return a;
}

bt::TruckModel<double> model_of(const bt::TruckParams<double>& p) {
  bt::TruckModel<double> m;
  EXPECT_EQ(bt::build_truck(p, m, nullptr), bt::BuildStatus::kOk);
  return m;
}

bt::TruckParams<double> undamped_truck() {
  auto p = bt::default_truck<double>();
  p.front.damping_Nspm = p.rear.damping_Nspm = 0.0;
  p.front.tire_damping_Nspm = p.rear.tire_damping_Nspm = 0.0;
  return p;
}

// Sorted angular frequencies [rad/s] of K x = w^2 M x.
std::vector<double> frequencies(const Mat7& K, const Mat7& M) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Mat7> es(K, M);
  std::vector<double> w;
  for (int i = 0; i < 7; ++i) w.push_back(std::sqrt(es.eigenvalues()(i)));
  std::sort(w.begin(), w.end());
  return w;
}

}  // namespace

// Linearise the implemented dynamics by central differences of the accelerations
// (dampers at zero), then compare with
//  (1) the stiffness and mass matrices assembled here from the parameters
//      (exact, same linear model): frequencies to 1e-6 relative;
//  (2) the textbook closed forms (Gillespie, Fundamentals of Vehicle Dynamics,
//      ch. 5), which neglect the wheel inertia in the body modes (series spring
//      k = k_s k_t / (k_s + k_t) per corner) and hold the body still for wheel hop:
//        heave/pitch: w^2 = (A + C)/2 -+ sqrt(((A - C)/2)^2 + B^2/(m_s I_y)),
//          A = 2(k_f + k_r)/m_s, C = 2(k_f a^2 + k_r b^2)/I_y, B = 2(k_r b - k_f a)
//        roll:        w^2 = (k_f t_f^2 + k_r t_r^2) / (2 I_x)
//        wheel hop:   w^2 = (k_s + k_t) / m_u
//      Both simplifications err by about the square of the body-to-hop frequency
//      ratio (~1-2 % here), so the closed forms must agree to 3 %.
TEST(TruckDynamics, LinearisedFrequenciesMatchClosedForms) {
  const auto p = undamped_truck();
  const auto m = model_of(p);
  bt::TruckInputs<double> in;
  Mat7 Kfd;
  const double eps = 1e-6;
  for (int k = 0; k < 7; ++k) {
    bt::TruckState<double> sp, sm;
    coordinate(sp, k) += eps;
    coordinate(sm, k) -= eps;
    Kfd.col(k) = -(accel7(m, sp, in) - accel7(m, sm, in)) / (2 * eps);
  }
  Mat7 M = Mat7::Zero();
  M.diagonal() << p.sprung_mass_kg, p.roll_inertia_kgm2, p.pitch_inertia_kgm2,
      p.front.unsprung_mass_kg, p.front.unsprung_mass_kg, p.rear.unsprung_mass_kg,
      p.rear.unsprung_mass_kg;
  const Mat7 Kimpl = M * Kfd;  // stiffness of the implementation

  const Mat7 K = boomrt::test::reference_stiffness(p);  // from the parameters
  EXPECT_LE((Kimpl - K).norm() / K.norm(), 1e-7);

  const auto w_impl = frequencies(0.5 * (Kimpl + Kimpl.transpose()), M);
  const auto w_ref = frequencies(K, M);
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(w_impl[i], w_ref[i], 1e-6 * w_ref[i]);

  const double kf = p.front.spring_rate_Npm * p.front.tire_rate_Npm /
                    (p.front.spring_rate_Npm + p.front.tire_rate_Npm);
  const double kr = p.rear.spring_rate_Npm * p.rear.tire_rate_Npm /
                    (p.rear.spring_rate_Npm + p.rear.tire_rate_Npm);
  const double a = p.cg_to_front_axle_m, b = p.cg_to_rear_axle_m;
  const double A = 2 * (kf + kr) / p.sprung_mass_kg;
  const double C = 2 * (kf * a * a + kr * b * b) / p.pitch_inertia_kgm2;
  const double B = 2 * (kr * b - kf * a);
  const double root = std::sqrt(0.25 * (A - C) * (A - C) + B * B / (p.sprung_mass_kg * p.pitch_inertia_kgm2));
  const double w_bp_lo = std::sqrt(0.5 * (A + C) - root), w_bp_hi = std::sqrt(0.5 * (A + C) + root);
  const double w_roll = std::sqrt((kf * p.front.track_m * p.front.track_m +
                                   kr * p.rear.track_m * p.rear.track_m) /
                                  (2 * p.roll_inertia_kgm2));
  const double w_hop_f = std::sqrt((p.front.spring_rate_Npm + p.front.tire_rate_Npm) / p.front.unsprung_mass_kg);
  const double w_hop_r = std::sqrt((p.rear.spring_rate_Npm + p.rear.tire_rate_Npm) / p.rear.unsprung_mass_kg);
  std::vector<double> closed = {w_bp_lo, w_bp_hi, w_roll, w_hop_f, w_hop_f, w_hop_r, w_hop_r};
  std::sort(closed.begin(), closed.end());
  const double two_pi = 6.283185307179586;
  for (int i = 0; i < 7; ++i) {
    std::printf("mode %d: linearised %.4f Hz, closed form %.4f Hz (%.2f %%)\n", i,
                w_impl[i] / two_pi, closed[i] / two_pi,
                100.0 * (w_impl[i] - closed[i]) / closed[i]);
    EXPECT_NEAR(w_impl[i], closed[static_cast<std::size_t>(i)], 0.03 * closed[static_cast<std::size_t>(i)]);
  }
  // The integrator's step against the fastest mode: semi-implicit Euler is stable
  // for w dt < 2; at 1 kHz the margin is large.
  EXPECT_LT(w_impl[6] * 1e-3, 0.2);
}

// Released from an offset under a held boom wrench on a slope, the damped model
// settles to exactly the quasi-static answer.
TEST(TruckDynamics, SettlesToQuasiStatic) {
  const auto m = boomrt::test::default_truck_model();
  bt::TruckInputs<double> in;
  in.cg_wrench.force_N = Vec3<double>(900, -400, -11e3);
  in.cg_wrench.moment_Nm = Vec3<double>(14e3, -9e3, 500);
  in.gravity_mps2 = bt::gravity_in_truck(kG, 0.04, -0.03);
  bt::QuasiStatic<double> qs;
  ASSERT_EQ(bt::quasi_static(m, in, qs), bt::QuasiStaticStatus::kOk);
  bt::TruckData<double> d;
  d.state.heave_m = 0.05;
  d.state.roll_rad = -0.02;
  d.state.pitch_rad = 0.01;
  d.state.wheel_m[1] = 0.01;
  for (int k = 0; k < 30000; ++k) ASSERT_EQ(bt::truck_step(m, d, in, 1e-3), bt::StepStatus::kOk);
  EXPECT_NEAR(d.state.heave_m, qs.state.heave_m, 1e-9);
  EXPECT_NEAR(d.state.roll_rad, qs.state.roll_rad, 1e-9);
  EXPECT_NEAR(d.state.pitch_rad, qs.state.pitch_rad, 1e-9);
  for (std::size_t i = 0; i < bt::kCorners; ++i) {
    EXPECT_NEAR(d.loads.load_N[i], qs.loads.load_N[i], 1e-6 * qs.loads.total_N);
    EXPECT_FALSE(d.loads.lifted[i]);
  }
}

// Settling onto three wheels: the same equilibrium with the rear right hanging.
TEST(TruckDynamics, SettlesToQuasiStaticOnThreeWheels) {
  const auto m = boomrt::test::default_truck_model();
  bt::TruckInputs<double> in;
  in.cg_wrench.moment_Nm = Vec3<double>(-0.97 * 5900 * kG * 0.95, 0, 0);
  bt::QuasiStatic<double> qs;
  ASSERT_EQ(bt::quasi_static(m, in, qs), bt::QuasiStaticStatus::kOk);
  ASSERT_EQ(qs.contacts, 3);
  bt::TruckData<double> d;
  d.state = qs.state;
  d.state.roll_rad += 0.002;  // a small push, not enough to tip
  for (int k = 0; k < 30000; ++k) bt::truck_step(m, d, in, 1e-3);
  for (std::size_t i = 0; i < bt::kCorners; ++i) {
    EXPECT_NEAR(d.loads.load_N[i], qs.loads.load_N[i], 1e-6 * qs.loads.total_N);
    EXPECT_EQ(d.loads.lifted[i], qs.loads.lifted[i]);
  }
}

// Without dampers, semi-implicit Euler keeps the energy within O(h) of its start
// and does not drift: halving the step halves the error.
TEST(TruckDynamics, ConservesEnergyWithoutDampers) {
  const auto m = model_of(undamped_truck());
  bt::TruckInputs<double> in;
  in.cg_wrench.force_N = Vec3<double>(0, 0, -8e3);
  in.cg_wrench.moment_Nm = Vec3<double>(6e3, -4e3, 0);
  bt::QuasiStatic<double> qs;
  ASSERT_EQ(bt::quasi_static(m, in, qs), bt::QuasiStaticStatus::kOk);
  const double e_rest = bt::truck_energy(m, qs.state, in);
  double err[2] = {0, 0}, drift[2] = {0, 0};
  for (int run = 0; run < 2; ++run) {
    const double dt = run == 0 ? 1e-3 : 0.5e-3;
    const int steps = static_cast<int>(10.0 / dt);
    bt::TruckData<double> d;
    d.state = qs.state;
    d.state.heave_m += 0.01;
    d.state.roll_rad += 0.003;
    d.state.wheel_m[2] -= 0.001;
    const double e0 = bt::truck_energy(m, d.state, in);
    const double e_osc = e0 - e_rest;  // what oscillates
    double first = 0, last = 0;
    const int window = static_cast<int>(1.0 / dt);
    for (int k = 0; k < steps; ++k) {
      ASSERT_EQ(bt::truck_step(m, d, in, dt), bt::StepStatus::kOk);
      for (std::size_t i = 0; i < bt::kCorners; ++i) ASSERT_FALSE(d.loads.lifted[i]);
      const double e = bt::truck_energy(m, d.state, in);
      err[run] = std::max(err[run], std::fabs(e - e0) / e_osc);
      if (k < window) first += e / window;
      if (k >= steps - window) last += e / window;
    }
    drift[run] = (last - first) / e_osc;
    std::printf("dt %.1f ms: max |E - E0| / E_osc = %.3e, drift over 9 s = %.3e\n", dt * 1e3,
                err[run], drift[run]);
  }
  EXPECT_LT(err[0], 0.05);
  EXPECT_GT(err[0] / err[1], 1.6);  // first order
  EXPECT_LT(err[0] / err[1], 2.5);
  EXPECT_LT(std::fabs(drift[0]), 0.1 * err[0]);
}

// A short, large roll-moment pulse lifts both right wheels; the loads never go
// negative, the lifted wheels carry nothing, the left pair carries the truck,
// and afterwards the truck lands and settles back on four wheels.
TEST(TruckDynamics, RollPulseLiftsOneSideAndLands) {
  const auto m = boomrt::test::default_truck_model();
  bt::TruckData<double> d;
  bt::TruckInputs<double> in;
  const double m_tip = 5900 * kG * 0.95;
  int both_right_lifted = 0;
  double max_roll = 0;
  for (int k = 0; k < 8000; ++k) {
    in.cg_wrench.moment_Nm.x() = k < 80 ? -1.5 * m_tip : 0.0;
    const auto status = bt::truck_step(m, d, in, 1e-3);
    ASSERT_EQ(status, bt::StepStatus::kOk) << k;
    double total = 0;
    for (std::size_t i = 0; i < bt::kCorners; ++i) {
      ASSERT_GE(d.loads.load_N[i], 0.0);
      if (d.loads.lifted[i]) {
        ASSERT_EQ(d.loads.load_N[i], 0.0);
      }
      total += d.loads.load_N[i];
    }
    EXPECT_NEAR(d.loads.total_N, total, 1e-9 * total);
    if (d.loads.lifted[1] && d.loads.lifted[3]) {
      ++both_right_lifted;
      EXPECT_GT(d.loads.load_N[0] + d.loads.load_N[2], 0.0);
    }
    max_roll = std::max(max_roll, std::fabs(d.state.roll_rad));
  }
  std::printf("both right wheels off the ground for %d ms, max roll %.4f rad, %u lift-offs\n",
              both_right_lifted, max_roll, d.counters.lift_offs);
  EXPECT_GT(both_right_lifted, 20);
  EXPECT_GE(d.counters.lift_offs, 2u);
  EXPECT_GE(d.counters.touch_downs, 2u);
  for (std::size_t i = 0; i < bt::kCorners; ++i) {
    EXPECT_FALSE(d.loads.lifted[i]);
    EXPECT_NEAR(d.loads.load_N[i], m.static_load_N[i], 1e-3 * m.static_load_N[i]);
  }
}

TEST(TruckDynamics, RejectsBadInputAndCountsIt) {
  const auto m = boomrt::test::default_truck_model();
  bt::TruckData<double> d;
  d.state.heave_m = 0.01;
  const auto before = d.state;
  bt::TruckInputs<double> in;
  in.cg_wrench.force_N.y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(bt::truck_step(m, d, in, 1e-3), bt::StepStatus::kRejectedInput);
  in = bt::TruckInputs<double>{};
  EXPECT_EQ(bt::truck_step(m, d, in, 0.0), bt::StepStatus::kRejectedInput);
  EXPECT_EQ(bt::truck_step(m, d, in, -1e-3), bt::StepStatus::kRejectedInput);
  EXPECT_EQ(d.counters.rejected_inputs, 3u);
  EXPECT_EQ(d.state.heave_m, before.heave_m);
  EXPECT_EQ(bt::truck_step(m, d, in, 1e-3), bt::StepStatus::kOk);
  EXPECT_EQ(d.counters.steps, 4u);
}

// A sustained moment beyond tip-over: the linear model rolls away; the step says
// so once the small-angle range is left, and counts it.
TEST(TruckDynamics, ReportsLeavingTheSmallAngleRange) {
  const auto m = boomrt::test::default_truck_model();
  bt::TruckData<double> d;
  bt::TruckInputs<double> in;
  in.cg_wrench.moment_Nm.x() = -1.3 * 5900 * kG * 0.95;
  bt::StepStatus last = bt::StepStatus::kOk;
  for (int k = 0; k < 5000 && last == bt::StepStatus::kOk; ++k) last = bt::truck_step(m, d, in, 1e-3);
  EXPECT_EQ(last, bt::StepStatus::kOutOfRange);
  EXPECT_EQ(d.counters.out_of_range_steps, 1u);
  EXPECT_TRUE(d.loads.lifted[1] && d.loads.lifted[3]);
}

TEST(TruckDynamics, NoAllocationOver100kSteps) {
  const auto m = boomrt::test::default_truck_model();
  bt::TruckData<double> d;
  bt::TruckInputs<double> in;
  const bt::StabilityThresholds<double> thr;
  bt::QuasiStatic<double> qs;
  double sink = 0;
  {
    boomrt::test::AllocationScope scope;
    for (int k = 0; k < 100000; ++k) {
      in.cg_wrench.moment_Nm.x() = 20e3 * std::sin(1e-3 * k);
      in.road_height_m[0] = 0.01 * std::sin(3e-3 * k);
      bt::truck_step(m, d, in, 1e-3);
      const auto st = bt::evaluate_stability(m, d.loads, in.cg_wrench, in.gravity_mps2, thr);
      sink += st.force_angle_Nrad;
      if (k % 100 == 0) {
        bt::quasi_static(m, in, qs);
        sink += qs.loads.total_N;
      }
    }
    EXPECT_EQ(scope.allocations(), 0u);
  }
  EXPECT_TRUE(std::isfinite(sink));
  EXPECT_EQ(d.counters.steps, 100000u);
}

TEST(TruckDynamics, FloatStepTracksDouble) {
  const auto md = boomrt::test::default_truck_model();
  bt::TruckModel<float> mf;
  ASSERT_EQ(bt::build_truck(bt::default_truck<float>(), mf, nullptr), bt::BuildStatus::kOk);
  bt::TruckData<double> dd;
  bt::TruckData<float> df;
  bt::TruckInputs<double> ind;
  bt::TruckInputs<float> inf;
  ind.cg_wrench.moment_Nm = Vec3<double>(15e3, -8e3, 0);
  inf.cg_wrench.moment_Nm = ind.cg_wrench.moment_Nm.cast<float>();
  for (int k = 0; k < 3000; ++k) {
    bt::truck_step(md, dd, ind, 1e-3);
    bt::truck_step(mf, df, inf, 1e-3f);
  }
  for (std::size_t i = 0; i < bt::kCorners; ++i) {
    EXPECT_NEAR(static_cast<double>(df.loads.load_N[i]), dd.loads.load_N[i], 1e-3 * dd.loads.load_N[i]);
  }
}
