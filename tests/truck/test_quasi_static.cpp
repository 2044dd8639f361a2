// Quasi-static wheel loads: balance identities, symmetry, lift-off, tip-over.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "boomrt/truck/truck.hpp"
#include "truck_test_util.hpp"

namespace bt = boomrt::truck;
using boomrt::Vec3;
using boomrt::Wrench;

namespace {

constexpr double kG = 9.80665;
constexpr double kVehicleMass = 5000.0 + 2 * 175.0 + 2 * 275.0;
constexpr double kWeight = kVehicleMass * kG;
constexpr double kHalfTrack = 0.95;

Wrench<double> wrench(double fx, double fy, double fz, double mx, double my, double mz) {
  Wrench<double> w;
  w.force_N = Vec3<double>(fx, fy, fz);
  w.moment_Nm = Vec3<double>(mx, my, mz);
  return w;
}

void expect_balance(const bt::TruckModel<double>& m, const bt::TruckInputs<double>& in,
                    const bt::QuasiStatic<double>& qs) {
  const auto req = boomrt::test::required_balance(m.params, in.cg_wrench, in.gravity_mps2);
  double sn = 0, sx = 0, sy = 0;
  for (std::size_t i = 0; i < bt::kCorners; ++i) {
    EXPECT_GE(qs.loads.load_N[i], 0.0);
    sn += qs.loads.load_N[i];
    sx += m.x_m[i] * qs.loads.load_N[i];
    sy += m.y_m[i] * qs.loads.load_N[i];
  }
  // Relative to the truck's weight (forces) and weight times 1 m (moments).
  EXPECT_LE(std::fabs(sn - req.sum_N) / kWeight, 1e-9);
  EXPECT_LE(std::fabs(sy - req.sum_y_N) / kWeight, 1e-9);
  EXPECT_LE(std::fabs(sx - req.sum_x_N) / kWeight, 1e-9);
  EXPECT_NEAR(qs.loads.total_N, sn, 1e-9 * kWeight);
}

}  // namespace

TEST(QuasiStatic, UnloadedTruckOnLevelGroundIsTheReference) {
  const auto m = boomrt::test::default_truck_model();
  bt::TruckInputs<double> in;
  bt::QuasiStatic<double> qs;
  ASSERT_EQ(bt::quasi_static(m, in, qs), bt::QuasiStaticStatus::kOk);
  EXPECT_EQ(qs.contacts, 4);
  for (std::size_t i = 0; i < bt::kCorners; ++i) {
    EXPECT_NEAR(qs.loads.load_N[i], m.static_load_N[i], 1e-9 * kWeight);
    EXPECT_NEAR(qs.state.wheel_m[i], 0.0, 1e-12);
  }
  EXPECT_NEAR(qs.state.heave_m, 0.0, 1e-12);
  EXPECT_NEAR(qs.state.roll_rad, 0.0, 1e-12);
  EXPECT_NEAR(qs.state.pitch_rad, 0.0, 1e-12);
}

// Random wrenches, slopes and road heights: every equilibrium found balances the
// applied loads to rounding, on four wheels and on three.
TEST(QuasiStatic, BalanceIdentitiesOnRandomWrenchesAndSlopes) {
  const auto m = boomrt::test::default_truck_model();
  std::mt19937 rng(20261213u);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int four = 0, three = 0, tipped = 0;
  for (int k = 0; k < 4000; ++k) {
    bt::TruckInputs<double> in;
    in.cg_wrench = wrench(3e3 * u(rng), 3e3 * u(rng), -15e3 * (0.5 + 0.5 * u(rng)),
                          70e3 * u(rng), 70e3 * u(rng), 5e3 * u(rng));
    const double deg = 3.14159265358979323846 / 180.0;
    in.gravity_mps2 = bt::gravity_in_truck(kG, 6.0 * deg * u(rng), 6.0 * deg * u(rng));
    for (std::size_t i = 0; i < bt::kCorners; ++i) in.road_height_m[i] = 0.02 * u(rng);
    bt::QuasiStatic<double> qs;
    const auto status = bt::quasi_static(m, in, qs);
    if (status == bt::QuasiStaticStatus::kTipOver) {
      ++tipped;
      continue;
    }
    ASSERT_EQ(status, bt::QuasiStaticStatus::kOk);
    (qs.contacts == 4 ? four : three)++;
    expect_balance(m, in, qs);
  }
  std::printf("random cases: %d on four wheels, %d on three, %d tipped\n", four, three, tipped);
  EXPECT_GT(four, 100);
  EXPECT_GT(three, 100);
  EXPECT_GT(tipped, 10);
}

// The equilibrium is a rest point of the dynamic model (same equations, other code
// path): every acceleration vanishes there, on four wheels and on three.
TEST(QuasiStatic, EquilibriumIsARestPointOfTheDynamics) {
  const auto m = boomrt::test::default_truck_model();
  const Wrench<double> cases[] = {wrench(800, -500, -11e3, 9e3, -14e3, 300),
                                  wrench(300, 0, -2e3, -0.99 * kWeight * kHalfTrack, 0, 0)};
  const Vec3<double> gravities[] = {bt::gravity_in_truck(kG, 0.03, -0.04),
                                    bt::gravity_in_truck(kG, -0.01, 0.01)};
  int three = 0;
  for (int c = 0; c < 2; ++c) {
    const Wrench<double>& w = cases[c];
    bt::TruckInputs<double> in;
    in.cg_wrench = w;
    in.gravity_mps2 = gravities[c];
    bt::QuasiStatic<double> qs;
    ASSERT_EQ(bt::quasi_static(m, in, qs), bt::QuasiStaticStatus::kOk);
    three += qs.contacts == 3;
    Vec3<double> body;
    bt::Corners<double> wheel;
    bt::WheelLoads<double> loads;
    bt::accelerations(m, qs.state, in, bt::body_generalised_forces(m, w, in.gravity_mps2), body,
                      wheel, loads);
    EXPECT_NEAR(body(0), 0.0, 1e-9);
    EXPECT_NEAR(body(1), 0.0, 1e-9);
    EXPECT_NEAR(body(2), 0.0, 1e-9);
    for (std::size_t i = 0; i < bt::kCorners; ++i) {
      EXPECT_NEAR(wheel[i], 0.0, 1e-8);
      EXPECT_NEAR(loads.load_N[i], qs.loads.load_N[i], 1e-6);
      EXPECT_EQ(loads.lifted[i], qs.loads.lifted[i]);
    }
  }
  EXPECT_EQ(three, 1);
}

TEST(QuasiStatic, SymmetricCasesGiveSymmetricLoads) {
  const auto m = boomrt::test::default_truck_model();
  bt::TruckInputs<double> in;
  in.cg_wrench = wrench(1200, 0, -10e3, 0, -7e3, 0);  // in the x-z plane
  in.gravity_mps2 = bt::gravity_in_truck(kG, 0.0, 0.05);
  bt::QuasiStatic<double> qs;
  ASSERT_EQ(bt::quasi_static(m, in, qs), bt::QuasiStaticStatus::kOk);
  EXPECT_NEAR(qs.loads.load_N[0], qs.loads.load_N[1], 1e-10 * kWeight);
  EXPECT_NEAR(qs.loads.load_N[2], qs.loads.load_N[3], 1e-10 * kWeight);
  EXPECT_NEAR(qs.state.roll_rad, 0.0, 1e-14);

  // Mirroring the wrench and the slope in y swaps left and right.
  bt::TruckInputs<double> a, b;
  a.cg_wrench = wrench(300, 900, -8e3, 12e3, 4e3, 700);
  a.gravity_mps2 = bt::gravity_in_truck(kG, 0.04, -0.02);
  b.cg_wrench = wrench(300, -900, -8e3, -12e3, 4e3, -700);
  b.gravity_mps2 = bt::gravity_in_truck(kG, -0.04, -0.02);
  bt::QuasiStatic<double> qa, qb;
  ASSERT_EQ(bt::quasi_static(m, a, qa), bt::QuasiStaticStatus::kOk);
  ASSERT_EQ(bt::quasi_static(m, b, qb), bt::QuasiStaticStatus::kOk);
  EXPECT_NEAR(qa.loads.load_N[0], qb.loads.load_N[1], 1e-10 * kWeight);
  EXPECT_NEAR(qa.loads.load_N[1], qb.loads.load_N[0], 1e-10 * kWeight);
  EXPECT_NEAR(qa.loads.load_N[2], qb.loads.load_N[3], 1e-10 * kWeight);
  EXPECT_NEAR(qa.loads.load_N[3], qb.loads.load_N[2], 1e-10 * kWeight);
}

// A boom moment rolling the truck onto its left side (M_x < 0 puts load on the
// left: sum y N = -M_x). The whole vehicle tips about the left edge at
// M_x = -W t/2; before that the stiffer rear axle sheds its right wheel first.
TEST(QuasiStatic, LateralMomentLiftsWheelsThenTips) {
  const auto m = boomrt::test::default_truck_model();
  const double m_tip = kWeight * kHalfTrack;
  bt::TruckInputs<double> in;
  bt::QuasiStatic<double> qs;

  in.cg_wrench = wrench(0, 0, 0, -0.5 * m_tip, 0, 0);
  ASSERT_EQ(bt::quasi_static(m, in, qs), bt::QuasiStaticStatus::kOk);
  EXPECT_EQ(qs.contacts, 4);
  EXPECT_GT(qs.loads.load_N[0], qs.loads.load_N[1]);  // left heavier than right
  EXPECT_GT(qs.loads.load_N[2], qs.loads.load_N[3]);

  in.cg_wrench = wrench(0, 0, 0, -0.99 * m_tip, 0, 0);
  ASSERT_EQ(bt::quasi_static(m, in, qs), bt::QuasiStaticStatus::kOk);
  EXPECT_EQ(qs.contacts, 3);
  EXPECT_TRUE(qs.loads.lifted[3]);   // rear right
  EXPECT_FALSE(qs.loads.lifted[1]);  // front right still down, lightly
  EXPECT_EQ(qs.loads.load_N[3], 0.0);
  EXPECT_GT(qs.loads.load_N[1], 0.0);
  EXPECT_NEAR(qs.loads.load_N[0] + qs.loads.load_N[1] + qs.loads.load_N[2], kWeight,
              1e-9 * kWeight);  // the three remaining wheels carry everything
  expect_balance(m, in, qs);
  // The lifted wheel hangs above the road.
  EXPECT_LT(m.static_load_N[3] - m.tire_rate_Npm[3] * qs.state.wheel_m[3], 0.0);

  in.cg_wrench = wrench(0, 0, 0, -1.01 * m_tip, 0, 0);
  EXPECT_EQ(bt::quasi_static(m, in, qs), bt::QuasiStaticStatus::kTipOver);
  EXPECT_EQ(qs.contacts, 0);
  EXPECT_EQ(qs.loads.total_N, 0.0);
}

// Where exactly the rear right lifts, from the four-wheel solution's linearity:
// the set changes to three wheels at the moment that zeroes its load.
TEST(QuasiStatic, LiftOffMomentFromLinearity) {
  const auto m = boomrt::test::default_truck_model();
  bt::TruckInputs<double> in;
  bt::QuasiStatic<double> q0, q1;
  in.cg_wrench = wrench(0, 0, 0, 0, 0, 0);
  ASSERT_EQ(bt::quasi_static(m, in, q0), bt::QuasiStaticStatus::kOk);
  in.cg_wrench = wrench(0, 0, 0, -1000.0, 0, 0);
  ASSERT_EQ(bt::quasi_static(m, in, q1), bt::QuasiStaticStatus::kOk);
  const double slope = (q1.loads.load_N[3] - q0.loads.load_N[3]) / -1000.0;
  const double m_lift = -q0.loads.load_N[3] / slope;  // negative M_x
  std::printf("rear right lifts at M_x = %.1f N m (tip-over at %.1f)\n", m_lift,
              -kWeight * kHalfTrack);
  in.cg_wrench = wrench(0, 0, 0, m_lift * 0.999, 0, 0);
  ASSERT_EQ(bt::quasi_static(m, in, q1), bt::QuasiStaticStatus::kOk);
  EXPECT_EQ(q1.contacts, 4);
  in.cg_wrench = wrench(0, 0, 0, m_lift * 1.001, 0, 0);
  ASSERT_EQ(bt::quasi_static(m, in, q1), bt::QuasiStaticStatus::kOk);
  EXPECT_EQ(q1.contacts, 3);
  EXPECT_TRUE(q1.loads.lifted[3]);
}

TEST(QuasiStatic, RejectsNonFiniteInput) {
  const auto m = boomrt::test::default_truck_model();
  bt::TruckInputs<double> in;
  in.cg_wrench.moment_Nm.x() = std::numeric_limits<double>::quiet_NaN();
  bt::QuasiStatic<double> qs;
  EXPECT_EQ(bt::quasi_static(m, in, qs), bt::QuasiStaticStatus::kRejectedInput);
  in = bt::TruckInputs<double>{};
  in.road_height_m[2] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(bt::quasi_static(m, in, qs), bt::QuasiStaticStatus::kRejectedInput);
}

TEST(QuasiStatic, FloatAgreesWithDouble) {
  const auto md = boomrt::test::default_truck_model();
  bt::TruckModel<float> mf;
  ASSERT_EQ(bt::build_truck(bt::default_truck<float>(), mf, nullptr), bt::BuildStatus::kOk);
  bt::TruckInputs<double> ind;
  ind.cg_wrench = wrench(500, -300, -10e3, 15e3, -9e3, 200);
  ind.gravity_mps2 = bt::gravity_in_truck(kG, 0.05, 0.02);
  bt::TruckInputs<float> inf;
  inf.cg_wrench.force_N = ind.cg_wrench.force_N.cast<float>();
  inf.cg_wrench.moment_Nm = ind.cg_wrench.moment_Nm.cast<float>();
  inf.gravity_mps2 = ind.gravity_mps2.cast<float>();
  bt::QuasiStatic<double> qd;
  bt::QuasiStatic<float> qf;
  ASSERT_EQ(bt::quasi_static(md, ind, qd), bt::QuasiStaticStatus::kOk);
  ASSERT_EQ(bt::quasi_static(mf, inf, qf), bt::QuasiStaticStatus::kOk);
  for (std::size_t i = 0; i < bt::kCorners; ++i) {
    EXPECT_NEAR(static_cast<double>(qf.loads.load_N[i]), qd.loads.load_N[i], 1e-4 * kWeight);
  }
}

// Against an independent reference: the full 7x7 linear stiffness system assembled
// here from the parameters (no condensation, no preload solve: the reference
// preloads from the lever rule), solved by Eigen. Four-wheel cases only.
TEST(QuasiStatic, MatchesFullStiffnessSolveOnFourWheels) {
  const auto m = boomrt::test::default_truck_model();
  const auto p = bt::default_truck<double>();
  using Mat7 = Eigen::Matrix<double, 7, 7>;
  using Vec7 = Eigen::Matrix<double, 7, 1>;
  const double a = p.cg_to_front_axle_m, b = p.cg_to_rear_axle_m, L = a + b;
  const double ms = p.sprung_mass_kg;
  const Mat7 K = boomrt::test::reference_stiffness(p);
  double mu[4], kt[4], n0[4];
  for (int i = 0; i < 4; ++i) {
    const auto& ax = i < 2 ? p.front : p.rear;
    mu[i] = ax.unsprung_mass_kg;
    kt[i] = ax.tire_rate_Npm;
    n0[i] = ms * kG * (i < 2 ? b : a) / L / 2.0 + mu[i] * kG;
  }
  std::mt19937 rng(99u);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int checked = 0;
  for (int k = 0; k < 500; ++k) {
    bt::TruckInputs<double> in;
    in.cg_wrench = wrench(2e3 * u(rng), 2e3 * u(rng), -12e3 * (0.5 + 0.5 * u(rng)), 25e3 * u(rng),
                          25e3 * u(rng), 3e3 * u(rng));
    in.gravity_mps2 = bt::gravity_in_truck(kG, 0.08 * u(rng), 0.08 * u(rng));
    for (std::size_t i = 0; i < 4; ++i) in.road_height_m[i] = 0.01 * u(rng);
    const Vec3<double>& g = in.gravity_mps2;
    const Wrench<double>& w = in.cg_wrench;
    const double h = p.cg_height_m;
    // Generalised forces minus those of the reference (level, no boom).
    Vec7 rhs;
    rhs(0) = w.force_N.z() + ms * g.z() + ms * kG;
    rhs(1) = w.moment_Nm.x() - h * (w.force_N.y() + ms * g.y());
    rhs(2) = w.moment_Nm.y() + h * (w.force_N.x() + ms * g.x());
    for (int i = 0; i < 4; ++i) {
      rhs(3 + i) = mu[i] * (kG + g.z()) + kt[i] * in.road_height_m[static_cast<std::size_t>(i)];
    }
    const Vec7 q = K.ldlt().solve(rhs);
    double loads[4];
    bool all_down = true;
    for (int i = 0; i < 4; ++i) {
      loads[i] = n0[i] + kt[i] * (in.road_height_m[static_cast<std::size_t>(i)] - q(3 + i));
      all_down = all_down && loads[i] > 0.0;
    }
    if (!all_down) continue;
    bt::QuasiStatic<double> qs;
    ASSERT_EQ(bt::quasi_static(m, in, qs), bt::QuasiStaticStatus::kOk);
    ASSERT_EQ(qs.contacts, 4);
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_NEAR(qs.loads.load_N[i], loads[i], 1e-9 * kWeight);
      EXPECT_NEAR(qs.state.wheel_m[i], q(3 + static_cast<Eigen::Index>(i)), 1e-12);
    }
    EXPECT_NEAR(qs.state.heave_m, q(0), 1e-12);
    EXPECT_NEAR(qs.state.roll_rad, q(1), 1e-12);
    EXPECT_NEAR(qs.state.pitch_rad, q(2), 1e-12);
    ++checked;
  }
  EXPECT_GT(checked, 300);
}
