// Stability measures: closed-form force angles, agreement of the three measures at
// the tipping point, thresholds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "boomrt/truck/truck.hpp"
#include "truck_test_util.hpp"

namespace bt = boomrt::truck;
using boomrt::Vec3;
using boomrt::Wrench;

namespace {
constexpr double kG = 9.80665;
constexpr double kWeight = 5900.0 * kG;
}  // namespace

// The unloaded truck on level ground: the side edges' force angle is the static
// stability angle atan(t / 2h) (the net force is the weight through the CG, and
// the unsprung weights add no moment about the x axis), the load ratio is 1 and
// the centre of pressure is the combined CG's ground projection.
TEST(Stability, UnloadedTruckClosedForms) {
  const auto m = boomrt::test::default_truck_model();
  bt::TruckInputs<double> in;
  const auto a = bt::assess_truck(m, in, bt::StabilityThresholds<double>{});
  ASSERT_EQ(a.status, bt::QuasiStaticStatus::kOk);
  const auto& st = a.stability;
  const double side = std::atan(0.95 / 1.05);
  EXPECT_NEAR(st.edge_angle_rad[bt::index(bt::Edge::kLeft)], side, 1e-12);
  EXPECT_NEAR(st.edge_angle_rad[bt::index(bt::Edge::kRight)], side, 1e-12);
  EXPECT_NEAR(st.min_load_ratio, 1.0, 1e-12);
  const double x_cg = (2 * 175.0 * 2.58 - 2 * 275.0 * 1.72) / 5900.0;
  EXPECT_NEAR(st.cop_x_m, x_cg, 1e-12);
  EXPECT_NEAR(st.cop_y_m, 0.0, 1e-12);
  EXPECT_NEAR(st.cop_margin_m, 0.95, 1e-12);  // nearest edges are the sides
  EXPECT_TRUE(st.critical_edge == bt::Edge::kLeft || st.critical_edge == bt::Edge::kRight);
  EXPECT_NEAR(st.force_angle_Nrad, side * kWeight, 1e-9 * kWeight);
  EXPECT_FALSE(st.tip_over);
  EXPECT_FALSE(st.tip_over_imminent);
  // Front and rear edges are farther from the CG than the sides (a - x_cg and
  // b + x_cg against t/2), so they are not critical.
  EXPECT_GT(st.edge_angle_rad[bt::index(bt::Edge::kFront)], side);
  EXPECT_GT(st.edge_angle_rad[bt::index(bt::Edge::kRear)], side);
}

// A truck whose wheels weigh (almost) nothing is a point mass at its CG height h:
// on level ground the force angles are atan(d / h) for an edge at distance d, and
// on a slope of angle s falling to the right the right edge's angle drops by
// exactly s and the left edge's rises by s.
TEST(Stability, PointMassTruckOnSlopes) {
  auto p = bt::default_truck<double>();
  p.front.unsprung_mass_kg = p.rear.unsprung_mass_kg = 1e-9;
  bt::TruckModel<double> m;
  ASSERT_EQ(bt::build_truck(p, m, nullptr), bt::BuildStatus::kOk);
  const bt::StabilityThresholds<double> thr;
  const auto level = bt::assess_truck(m, Wrench<double>{}, 0.0, 0.0, thr);
  ASSERT_EQ(level.status, bt::QuasiStaticStatus::kOk);
  const double h = 1.05;
  EXPECT_NEAR(level.stability.edge_angle_rad[bt::index(bt::Edge::kFront)], std::atan(2.58 / h), 1e-9);
  EXPECT_NEAR(level.stability.edge_angle_rad[bt::index(bt::Edge::kRear)], std::atan(1.72 / h), 1e-9);
  const double side = std::atan(0.95 / h);
  for (double s : {0.05, 0.1, 0.3}) {
    const auto a = bt::assess_truck(m, Wrench<double>{}, s, 0.0, thr);  // roll s: left up
    ASSERT_EQ(a.status, bt::QuasiStaticStatus::kOk);
    EXPECT_NEAR(a.stability.edge_angle_rad[bt::index(bt::Edge::kRight)], side - s, 1e-9);
    EXPECT_NEAR(a.stability.edge_angle_rad[bt::index(bt::Edge::kLeft)], side + s, 1e-9);
    EXPECT_EQ(a.stability.critical_edge, bt::Edge::kRight);
    EXPECT_GT(a.loads.load_N[1], a.loads.load_N[0]);  // downhill right is heavier
    // CoP: the weight's line through the CG meets the ground h tan(s) downhill.
    EXPECT_NEAR(a.stability.cop_y_m, -h * std::tan(s), 1e-9);
    const auto b = bt::assess_truck(m, Wrench<double>{}, 0.0, s, thr);  // pitch s: nose down
    EXPECT_NEAR(b.stability.edge_angle_rad[bt::index(bt::Edge::kFront)], std::atan(2.58 / h) - s, 1e-9);
    EXPECT_NEAR(b.stability.cop_x_m, h * std::tan(s), 1e-9);
  }
  // Beyond the static stability angle the truck rolls over.
  const auto over = bt::assess_truck(m, Wrench<double>{}, side + 0.01, 0.0, thr);
  EXPECT_EQ(over.status, bt::QuasiStaticStatus::kTipOver);
  EXPECT_LT(over.stability.force_angle_Nrad, 0.0);
  EXPECT_EQ(over.stability.critical_edge, bt::Edge::kRight);
}

// Along any direction of boom load, the centre of pressure leaves the polygon and
// the force angle turns negative at the same wrench, and exactly there the
// quasi-static solve stops finding an equilibrium.
TEST(Stability, MeasuresAgreeAtTheTippingPoint) {
  const auto m = boomrt::test::default_truck_model();
  std::mt19937 rng(7u);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const bt::StabilityThresholds<double> thr;
  for (int k = 0; k < 200; ++k) {
    Wrench<double> dir;
    // A moment of unit size in a random direction with a small vertical force, so
    // that growing it always drives the centre of pressure out (|M / F_z| >= 10 m).
    const double psi = 3.14159265358979323846 * u(rng);
    dir.force_N = Vec3<double>(0.02 * u(rng), 0.02 * u(rng), -0.05 - 0.05 * u(rng));
    dir.moment_Nm = Vec3<double>(std::cos(psi), std::sin(psi), 0.2 * u(rng));
    const Vec3<double> g = bt::gravity_in_truck(kG, 0.08 * u(rng), 0.08 * u(rng));
    auto at = [&](double scale) {
      Wrench<double> w;
      w.force_N = scale * dir.force_N;
      w.moment_Nm = scale * dir.moment_Nm;
      bt::TruckInputs<double> in;
      in.cg_wrench = w;
      in.gravity_mps2 = g;
      return bt::assess_truck(m, in, thr);
    };
    // Bisect the scale at which the CoP margin crosses zero.
    double lo = 0.0, hi = 1e6;
    ASSERT_GT(at(lo).stability.cop_margin_m, 0.0);
    ASSERT_LT(at(hi).stability.cop_margin_m, 0.0);
    for (int it = 0; it < 200 && hi - lo > 1e-9 * hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      (at(mid).stability.cop_margin_m > 0.0 ? lo : hi) = mid;
    }
    const auto inside = at(lo * (1 - 1e-6));
    const auto outside = at(hi * (1 + 1e-6));
    EXPECT_GT(inside.stability.force_angle_Nrad, 0.0);
    EXPECT_LT(outside.stability.force_angle_Nrad, 0.0);
    EXPECT_EQ(inside.stability.critical_edge, inside.stability.cop_edge);
    EXPECT_EQ(inside.status, bt::QuasiStaticStatus::kOk);
    EXPECT_EQ(outside.status, bt::QuasiStaticStatus::kTipOver);
    EXPECT_TRUE(outside.stability.tip_over);
    EXPECT_FALSE(inside.stability.tip_over);
    EXPECT_TRUE(inside.stability.tip_over_imminent);  // margins at zero are below thresholds
    EXPECT_LT(inside.stability.min_load_ratio, 1e-3); // a wheel pair is about to leave
  }
}

// Per tick, from the dynamic loads: the loads' own CoP equals the applied one at rest.
TEST(Stability, PerTickFromLoadsMatchesQuasiStatic) {
  const auto m = boomrt::test::default_truck_model();
  bt::TruckInputs<double> in;
  in.cg_wrench.force_N = Vec3<double>(300, 200, -9e3);
  in.cg_wrench.moment_Nm = Vec3<double>(-20e3, 8e3, 0);
  in.gravity_mps2 = bt::gravity_in_truck(kG, -0.03, 0.02);
  const bt::StabilityThresholds<double> thr;
  const auto a = bt::assess_truck(m, in, thr);
  ASSERT_EQ(a.status, bt::QuasiStaticStatus::kOk);
  const auto st = bt::evaluate_stability(m, a.loads, in.cg_wrench, in.gravity_mps2, thr);
  EXPECT_NEAR(st.cop_x_m, a.stability.cop_x_m, 1e-9);
  EXPECT_NEAR(st.cop_y_m, a.stability.cop_y_m, 1e-9);
  EXPECT_NEAR(st.cop_margin_m, a.stability.cop_margin_m, 1e-9);
  EXPECT_NEAR(st.force_angle_Nrad, a.stability.force_angle_Nrad, 1e-9);
  EXPECT_NEAR(st.applied_force_angle_Nrad, a.stability.force_angle_Nrad, 1e-9);
  EXPECT_EQ(st.critical_edge, a.stability.critical_edge);
  EXPECT_FALSE(st.tip_over);
  EXPECT_FALSE(st.applied_tip_over);
  EXPECT_EQ(st.min_load_corner, a.stability.min_load_corner);
}

TEST(Stability, ThresholdsRaiseTheImminentFlag) {
  const auto m = boomrt::test::default_truck_model();
  bt::TruckInputs<double> in;
  bt::StabilityThresholds<double> thr;
  EXPECT_FALSE(bt::assess_truck(m, in, thr).stability.tip_over_imminent);
  thr.min_cop_margin_m = 0.96;  // above the unloaded truck's 0.95 m
  EXPECT_TRUE(bt::assess_truck(m, in, thr).stability.tip_over_imminent);
  EXPECT_FALSE(bt::assess_truck(m, in, thr).stability.tip_over);
  thr = bt::StabilityThresholds<double>{};
  thr.min_load_ratio = 1.01;
  EXPECT_TRUE(bt::assess_truck(m, in, thr).stability.tip_over_imminent);
  thr = bt::StabilityThresholds<double>{};
  thr.min_force_angle_Nrad = 0.75 * kWeight;  // above atan(0.95/1.05) W = 0.735 W
  EXPECT_TRUE(bt::assess_truck(m, in, thr).stability.tip_over_imminent);
}

TEST(Stability, NonFiniteInputIsRejectedNotStable) {
  const auto m = boomrt::test::default_truck_model();
  bt::TruckInputs<double> in;
  in.gravity_mps2.x() = std::nan("");
  const auto a = bt::assess_truck(m, in, bt::StabilityThresholds<double>{});
  EXPECT_EQ(a.status, bt::QuasiStaticStatus::kRejectedInput);
  EXPECT_TRUE(a.stability.tip_over);
  EXPECT_TRUE(a.stability.rejected_input);
  // Per tick: a NaN load fails safe.
  bt::WheelLoads<double> loads;
  loads.load_N = m.static_load_N;
  loads.load_N[2] = std::nan("");
  const auto st = bt::evaluate_stability(m, loads, Wrench<double>{}, Vec3<double>(0, 0, -kG),
                                         bt::StabilityThresholds<double>{});
  EXPECT_TRUE(st.rejected_input);
  EXPECT_TRUE(st.tip_over);
  EXPECT_TRUE(st.tip_over_imminent);
}

// The per-tick path finds the minimum force angle by a pseudo-angle and one atan2;
// it must pick the same edge and value as the all-edges path, whatever the load.
TEST(Stability, PerTickMinimumMatchesAllEdges) {
  const auto m = boomrt::test::default_truck_model();
  std::mt19937 rng(11u);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const bt::StabilityThresholds<double> thr;
  for (int k = 0; k < 2000; ++k) {
    bt::TruckInputs<double> in;
    in.cg_wrench.force_N = Vec3<double>(5e3 * u(rng), 5e3 * u(rng), -20e3 * (0.5 + 0.5 * u(rng)));
    in.cg_wrench.moment_Nm = Vec3<double>(90e3 * u(rng), 90e3 * u(rng), 5e3 * u(rng));
    in.gravity_mps2 = bt::gravity_in_truck(kG, 0.2 * u(rng), 0.2 * u(rng));
    const auto a = bt::assess_truck(m, in, thr);
    double min_angle = 1e9;
    for (double v : a.stability.edge_angle_rad) min_angle = std::min(min_angle, v);
    EXPECT_DOUBLE_EQ(a.stability.force_angle_rad, min_angle);
    bt::WheelLoads<double> loads;
    loads.load_N = m.static_load_N;  // any loads: the applied force angle does not use them
    const auto st = bt::evaluate_stability(m, loads, in.cg_wrench, in.gravity_mps2, thr);
    EXPECT_EQ(st.applied_critical_edge, a.stability.critical_edge);
    EXPECT_DOUBLE_EQ(st.applied_force_angle_rad, a.stability.force_angle_rad);
    EXPECT_EQ(st.applied_tip_over, a.stability.tip_over);
    // With the quasi-static loads (the truck at rest) the per-tick force angle, the
    // one from the loads, is the same measure: same edge, same value to rounding.
    if (a.status != bt::QuasiStaticStatus::kOk) continue;
    const auto rest = bt::evaluate_stability(m, a.loads, in.cg_wrench, in.gravity_mps2, thr);
    EXPECT_EQ(rest.critical_edge, a.stability.critical_edge);
    EXPECT_NEAR(rest.force_angle_rad, a.stability.force_angle_rad, 1e-9);
    EXPECT_DOUBLE_EQ(rest.edge_angle_rad[bt::index(rest.critical_edge)], rest.force_angle_rad);
  }
}

TEST(Stability, ThresholdValidation) {
  bt::StabilityThresholds<double> t;
  bt::ThresholdField where = bt::ThresholdField::kMinLoadRatio;
  EXPECT_EQ(bt::check_thresholds(t, &where), bt::TruckError::kOk);
  EXPECT_EQ(where, bt::ThresholdField::kNone);
  t.min_cop_margin_m = -0.1;
  EXPECT_EQ(bt::check_thresholds(t, &where), bt::TruckError::kNegative);
  EXPECT_EQ(where, bt::ThresholdField::kMinCopMargin);
  EXPECT_STREQ(bt::threshold_field_key(where), "truck.stability.min_cop_margin");
  t = bt::StabilityThresholds<double>{};
  t.min_force_angle_Nrad = std::nan("");
  EXPECT_EQ(bt::check_thresholds(t, &where), bt::TruckError::kNonFinite);
  EXPECT_EQ(where, bt::ThresholdField::kMinForceAngle);
}
