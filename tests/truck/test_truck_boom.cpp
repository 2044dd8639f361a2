// The truck under the real boom: CG wrench from RNE (core/), wheel loads and
// stability from the truck model.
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


// Static boom on level ground: the ground loads' centre of pressure is the ground
// projection of the combined truck + boom centre of mass, computed here from
// forward kinematics (not from RNE).
TEST(TruckWithBoom, CentreOfPressureIsCombinedCentreOfMass) {
  const auto truck = boomrt::test::default_truck_model();
  Boom boom(kRatedKg);
  for (const Q5& q : {pose(0, 15, 20, 0.6, 10), pose(130, 40, -10, 1.2, 70), pose(270, 0, 0, 1.2, 0)}) {
    const auto w = boom.cg_wrench(q, kLevel);
    const auto a = bt::assess_truck(truck, w, 0.0, 0.0, bt::StabilityThresholds<double>{});
    ASSERT_EQ(a.status, bt::QuasiStaticStatus::kOk);
    boomrt::forward_kinematics(boom.model, boom.data, q);
    const Vec3<double> boom_cg = boom.model.R_mount * boomrt::boom_com(boom.model, boom.data) +
                                 boom.model.mount_position_m;
    const double mb = boom.model.total_mass_kg;
    double mx = mb * boom_cg.x(), my = mb * boom_cg.y(), mass = mb + truck.vehicle_mass_kg;
    for (std::size_t i = 0; i < bt::kCorners; ++i) {
      mx += truck.unsprung_mass_kg[i] * truck.x_m[i];
      my += truck.unsprung_mass_kg[i] * truck.y_m[i];
    }
    EXPECT_NEAR(a.stability.cop_x_m, mx / mass, 1e-9);
    EXPECT_NEAR(a.stability.cop_y_m, my / mass, 1e-9);
    EXPECT_NEAR(a.loads.total_N, mass * kG, 1e-9 * mass * kG);
  }
}

// Swinging the turntable from forward (0) to the left side (+90 deg) moves load
// from the right wheels to the left ones, steadily.
TEST(TruckWithBoom, SwingToTheLeftLoadsTheLeftWheels) {
  const auto truck = boomrt::test::default_truck_model();
  Boom boom(kRatedKg);
  const bt::StabilityThresholds<double> thr;
  double last_shift = -1.0;
  bt::WheelLoads<double> forward;
  for (int deg = 0; deg <= 90; deg += 5) {
    const auto a = bt::assess_truck(truck, boom.cg_wrench(pose(deg, 15, 20, 0.6, 0), kLevel), 0.0, 0.0, thr);
    ASSERT_EQ(a.status, bt::QuasiStaticStatus::kOk);
    const auto& n = a.loads.load_N;
    if (deg == 0) {
      forward = a.loads;
      EXPECT_NEAR(n[0], n[1], 1e-9 * n[0]);  // boom in the x-z plane: symmetric
      EXPECT_NEAR(n[2], n[3], 1e-9 * n[2]);
    }
    const double shift = (n[0] + n[2]) - (n[1] + n[3]);
    EXPECT_GT(shift, last_shift);
    last_shift = shift;
    if (deg == 90) {
      std::printf("turntable 0 -> 90 deg: fl %.0f -> %.0f, fr %.0f -> %.0f, rl %.0f -> %.0f, rr %.0f -> %.0f N\n",
                  forward.load_N[0], n[0], forward.load_N[1], n[1], forward.load_N[2], n[2],
                  forward.load_N[3], n[3]);
      EXPECT_GT(n[0], forward.load_N[0]);
      EXPECT_GT(n[2], forward.load_N[2]);
      EXPECT_LT(n[1], forward.load_N[1]);
      EXPECT_LT(n[3], forward.load_N[3]);
      EXPECT_LT(a.stability.cop_y_m, 0.95);
      EXPECT_GT(a.stability.cop_y_m, 0.0);
    }
  }
}

// Boom at full reach over the left side: raise the payload until a wheel lifts,
// then until the truck tips. A right wheel lifts first; the tip-over payload is
// larger; on either side of each the solver says so.
TEST(TruckWithBoom, PayloadSweepFindsLiftOffAndTipOver) {
  const auto truck = boomrt::test::default_truck_model();
  const Q5 q = pose(90, 0, 0, 1.2, 0);
  const bt::StabilityThresholds<double> thr;
  auto at = [&](double payload) {
    Boom boom(payload);
    return bt::assess_truck(truck, boom.cg_wrench(q, kLevel), 0.0, 0.0, thr);
  };
  auto bisect = [&](auto&& crossed) {
    double lo = 0.0, hi = 5000.0;
    EXPECT_FALSE(crossed(at(lo)));
    EXPECT_TRUE(crossed(at(hi)));
    while (hi - lo > 0.01) {
      const double mid = 0.5 * (lo + hi);
      (crossed(at(mid)) ? hi : lo) = mid;
    }
    return 0.5 * (lo + hi);
  };
  const double lift_kg = bisect([](const bt::TruckAssessment<double>& a) {
    return a.status != bt::QuasiStaticStatus::kOk || a.contacts < bt::kCorners;
  });
  const double tip_kg = bisect([](const bt::TruckAssessment<double>& a) {
    return a.status == bt::QuasiStaticStatus::kTipOver;
  });
  const auto just_lifted = at(lift_kg + 0.1);
  std::printf("full reach over the left side: a wheel lifts at %.2f kg payload (%s), tip-over at %.2f kg\n",
              lift_kg, just_lifted.loads.lifted[3] ? "rr" : (just_lifted.loads.lifted[1] ? "fr" : "?"),
              tip_kg);
  EXPECT_EQ(at(lift_kg - 0.1).contacts, 4);
  EXPECT_EQ(just_lifted.contacts, 3);
  EXPECT_TRUE(just_lifted.loads.lifted[1] || just_lifted.loads.lifted[3]);
  EXPECT_GT(tip_kg, lift_kg);
  const auto before_tip = at(tip_kg - 0.1);
  EXPECT_EQ(before_tip.status, bt::QuasiStaticStatus::kOk);
  EXPECT_LT(before_tip.stability.cop_margin_m, 1e-3);
  EXPECT_EQ(before_tip.stability.critical_edge, bt::Edge::kLeft);
  EXPECT_TRUE(at(tip_kg + 0.1).stability.tip_over);
}

