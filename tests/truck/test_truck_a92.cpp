// The ANSI A92.2-style stability check of the default truck with the default boom,
// over a grid of boom poses (slow under sanitizers: labelled slow).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "boom_on_truck.hpp"
#include "boomrt/truck/boom_load_cases.hpp"
#include "boomrt/truck/truck.hpp"
#include "truck_test_util.hpp"

namespace bt = boomrt::truck;
using boomrt::Vec3;
using boomrt::Wrench;
using namespace boomrt::test;  // Boom, pose, kDeg, kG, kRatedKg, kLevel

namespace {

struct CaseSet {
  std::vector<Wrench<double>> wrenches;
  std::vector<Vec3<double>> gravities;
  std::vector<Q5> poses;
  std::vector<double> downhill_deg;
};

// Every combination of joint positions on a grid spanning the joint ranges, for
// each gravity direction.
CaseSet grid_cases(double payload_kg, double turntable_step_deg, const std::vector<double>& downhill_deg,
             double slope_rad) {
  Boom boom(payload_kg);
  CaseSet set;
  const double lowers[] = {0, 15, 30, 45, 60, 75, 90};
  const double uppers[] = {-13.5, 0, 20, 40, 60, 80};
  const double extensions[] = {0.0, 1.2};
  const double buckets[] = {-76.0, 0.0};
  for (double dir : downhill_deg) {
    const Vec3<double> g = bt::gravity_on_slope(kG, slope_rad, dir * kDeg);
    for (double t = 0; t < 360.0; t += turntable_step_deg) {
      for (double lo : lowers) {
        for (double up : uppers) {
          for (double ex : extensions) {
            for (double bu : buckets) {
              const Q5 q = pose(t, lo, up, ex, bu);
              set.wrenches.push_back(boom.cg_wrench(q, g));
              set.gravities.push_back(g);
              set.poses.push_back(q);
              set.downhill_deg.push_back(dir);
            }
          }
        }
      }
    }
  }
  return set;
}

void print_check(const char* name, const bt::StabilityCheck<double>& c, const CaseSet& set) {
  const Q5& q = set.poses[c.worst_case];
  std::printf("%s: %s over %zu cases (%zu tip over, %zu lift a wheel); worst force angle %.1f N rad "
              "(%.4f rad, edge %s) at turntable %.0f deg, lower %.0f, upper %.1f, extension %.1f m, "
              "bucket %.0f, downhill %.0f deg; worst CoP margin %.4f m; worst load ratio %.4f\n",
              name, c.pass ? "PASS" : "FAIL", c.cases, c.tip_over_cases, c.lifted_wheel_cases,
              c.worst_force_angle_Nrad, c.worst_force_angle_rad, bt::edge_name(c.critical_edge),
              q(0) / kDeg, q(1) / kDeg, q(2) / kDeg, q(3), q(4) / kDeg, set.downhill_deg[c.worst_case],
              c.worst_cop_margin_m, c.worst_min_load_ratio);
}

}  // namespace

// ANSI A92.2-style stability test of the default truck: 1.5x rated platform load
// at every boom pose on level ground, and 1.33x on a 5-degree slope in every
// direction. Stable = an equilibrium on all four wheels with every measure > 0.
TEST(TruckWithBoom, AnsiA92StabilityCheck) {
  const auto truck = boomrt::test::default_truck_model();
  const bt::StabilityThresholds<double> thr;

  const CaseSet level = grid_cases(1.5 * kRatedKg, 5.0, {0.0}, 0.0);
  const auto c_level = bt::check_stability_cases(truck, level.wrenches.data(), level.gravities.data(),
                                                 level.wrenches.size(), thr);
  print_check("A92.2 level, 1.5 x 159 kg", c_level, level);

  std::vector<double> dirs;
  for (double d = 0; d < 360.0; d += 15.0) dirs.push_back(d);
  const CaseSet slope = grid_cases(1.33 * kRatedKg, 15.0, dirs, 5.0 * kDeg);
  const auto c_slope = bt::check_stability_cases(truck, slope.wrenches.data(), slope.gravities.data(),
                                                 slope.wrenches.size(), thr);
  print_check("A92.2 5 deg slope, 1.33 x 159 kg", c_slope, slope);

  // The worst pose reaches farthest sideways (lower and upper boom level, extended).
  const Q5& worst = level.poses[c_level.worst_case];
  EXPECT_NEAR(worst(1), 0.0, 1e-12);
  EXPECT_NEAR(worst(3), 1.2, 1e-12);
  EXPECT_TRUE(c_level.critical_edge == bt::Edge::kLeft || c_level.critical_edge == bt::Edge::kRight);
  // A slope in the worst direction with nearly the same load is worse than level.
  EXPECT_LT(c_slope.worst_force_angle_rad, c_level.worst_force_angle_rad);
  EXPECT_EQ(c_level.rejected_cases, 0u);
  // More payload is less stable: the rated load alone is better than 1.5x.
  const CaseSet rated = grid_cases(kRatedKg, 5.0, {0.0}, 0.0);
  const auto c_rated = bt::check_stability_cases(truck, rated.wrenches.data(), rated.gravities.data(),
                                                 rated.wrenches.size(), thr);
  EXPECT_GT(c_rated.worst_force_angle_Nrad, c_level.worst_force_angle_Nrad);
  // The verdicts (docs/truck.md states them): recorded so a model change that
  // flips them fails here and gets the document updated.
  EXPECT_EQ(c_level.tip_over_cases, 0u);
  EXPECT_EQ(c_slope.tip_over_cases, 0u);
}

// The core's streaming A92.2 check (what a tool calls) against the explicit case
// lists above, on a coarser grid: the same worst cases, to rounding.
TEST(TruckWithBoom, CoreA92CheckMatchesExplicitCases) {
  const auto truck = boomrt::test::default_truck_model();
  const bt::StabilityThresholds<double> thr;
  bt::PoseGrid<double, 5, 24> grid;
  grid.set_uniform(0, 0.0, 345.0 * kDeg, 24);
  grid.set_uniform(1, 0.0, 90.0 * kDeg, 7);
  const double uppers[] = {-13.5, 0, 20, 40, 60, 80};
  grid.count[2] = 6;
  for (std::size_t k = 0; k < 6; ++k) grid.values[2][k] = uppers[k] * kDeg;
  grid.set_uniform(3, 0.0, 1.2, 2);
  grid.set_uniform(4, -76.0 * kDeg, 0.0, 2);
  ASSERT_EQ(grid.size(), 24u * 7u * 6u * 2u * 2u);
  const auto r = bt::a92_stability_check(boomrt::test::default_boom_params(kRatedKg), kRatedKg, truck,
                                         grid, 24, thr);
  ASSERT_EQ(r.status, bt::A92Status::kOk);

  const CaseSet level = grid_cases(1.5 * kRatedKg, 15.0, {0.0}, 0.0);
  const auto c_level = bt::check_stability_cases(truck, level.wrenches.data(), level.gravities.data(),
                                                 level.wrenches.size(), thr);
  std::vector<double> dirs;
  for (double d = 0; d < 360.0; d += 15.0) dirs.push_back(d);
  const CaseSet slope = grid_cases(1.33 * kRatedKg, 15.0, dirs, 5.0 * kDeg);
  const auto c_slope = bt::check_stability_cases(truck, slope.wrenches.data(), slope.gravities.data(),
                                                 slope.wrenches.size(), thr);
  EXPECT_EQ(r.level.cases, c_level.cases);
  EXPECT_EQ(r.slope.cases, c_slope.cases);
  EXPECT_NEAR(r.level.worst_force_angle_Nrad, c_level.worst_force_angle_Nrad, 1e-9);
  EXPECT_NEAR(r.slope.worst_force_angle_Nrad, c_slope.worst_force_angle_Nrad, 1e-9);
  EXPECT_NEAR(r.level.worst_cop_margin_m, c_level.worst_cop_margin_m, 1e-12);
  EXPECT_NEAR(r.slope.worst_min_load_ratio, c_slope.worst_min_load_ratio, 1e-12);
  // (worst_case indices may differ: left and right mirror poses tie to rounding)
  EXPECT_EQ(r.pass, c_level.pass && c_slope.pass);
  std::printf("core A92.2 check on the 15-degree grid: %s (level %.1f N rad, slope %.1f N rad)\n",
              r.pass ? "PASS" : "FAIL", r.level.worst_force_angle_Nrad, r.slope.worst_force_angle_Nrad);
}

