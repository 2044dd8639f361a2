// TruckParams validation and build_truck's precomputation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <utility>

#include "boomrt/truck/truck.hpp"
#include "shipped_machines.hpp"

namespace bt = boomrt::truck;

TEST(TruckParams, DefaultTruckIsValid) {
  bt::TruckField where = bt::TruckField::kSprungMass;
  EXPECT_EQ(bt::check_truck(bt::default_truck<double>(), &where), bt::TruckError::kOk);
  EXPECT_EQ(where, bt::TruckField::kNone);
  EXPECT_EQ(bt::check_truck(bt::default_truck<float>(), nullptr), bt::TruckError::kOk);
}

// The truck tests use core's default truck (it needs no loader); it must be the
// default machine file's truck, field by field.
TEST(TruckParams, DefaultTruckIsTheDefaultMachineFilesTruck) {
  const bt::TruckParams<double> core = bt::default_truck<double>();
  const bt::TruckParams<double> file = boomrt::test::default_machine().truck;
  EXPECT_EQ(core.sprung_mass_kg, file.sprung_mass_kg);
  EXPECT_EQ(core.cg_to_front_axle_m, file.cg_to_front_axle_m);
  EXPECT_EQ(core.cg_to_rear_axle_m, file.cg_to_rear_axle_m);
  EXPECT_EQ(core.cg_height_m, file.cg_height_m);
  EXPECT_EQ(core.roll_inertia_kgm2, file.roll_inertia_kgm2);
  EXPECT_EQ(core.pitch_inertia_kgm2, file.pitch_inertia_kgm2);
  EXPECT_EQ(core.gravity_mps2, file.gravity_mps2);
  const std::pair<const bt::AxleParams<double>*, const bt::AxleParams<double>*> axles[] = {
      {&core.front, &file.front}, {&core.rear, &file.rear}};
  for (const auto& [c, f] : axles) {
    EXPECT_EQ(c->track_m, f->track_m);
    EXPECT_EQ(c->unsprung_mass_kg, f->unsprung_mass_kg);
    EXPECT_EQ(c->spring_rate_Npm, f->spring_rate_Npm);
    EXPECT_EQ(c->damping_Nspm, f->damping_Nspm);
    EXPECT_EQ(c->tire_rate_Npm, f->tire_rate_Npm);
    EXPECT_EQ(c->tire_damping_Nspm, f->tire_damping_Nspm);
  }
}

TEST(TruckParams, NamesTheOffendingField) {
  auto p = bt::default_truck<double>();
  p.rear.tire_rate_Npm = 0.0;
  bt::TruckField where = bt::TruckField::kNone;
  EXPECT_EQ(bt::check_truck(p, &where), bt::TruckError::kNotPositive);
  EXPECT_EQ(where, bt::TruckField::kRearTireRate);
  EXPECT_STREQ(bt::truck_field_key(where), "truck.rear.tire_rate");

  p = bt::default_truck<double>();
  p.front.damping_Nspm = -1.0;
  EXPECT_EQ(bt::check_truck(p, &where), bt::TruckError::kNegative);
  EXPECT_EQ(where, bt::TruckField::kFrontDamping);
  EXPECT_STREQ(bt::truck_field_key(where), "truck.front.damping");

  p = bt::default_truck<double>();
  p.front.damping_Nspm = 0.0;  // an undamped corner is allowed
  EXPECT_EQ(bt::check_truck(p, &where), bt::TruckError::kOk);

  p = bt::default_truck<double>();
  p.cg_height_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(bt::check_truck(p, &where), bt::TruckError::kNonFinite);
  EXPECT_EQ(where, bt::TruckField::kCgHeight);
  EXPECT_STRNE(bt::truck_error_message(bt::TruckError::kNonFinite), "");

  p = bt::default_truck<double>();
  p.gravity_mps2 = -9.8;
  EXPECT_EQ(bt::check_truck(p, &where), bt::TruckError::kNotPositive);
  EXPECT_STREQ(bt::truck_field_key(where), "environment.gravity");
}

TEST(TruckParams, EveryFieldHasAKey) {
  for (int f = 1; f <= static_cast<int>(bt::TruckField::kGravity); ++f) {
    EXPECT_GT(std::strlen(bt::truck_field_key(static_cast<bt::TruckField>(f))), 5u) << f;
  }
}

TEST(TruckBuild, RefusesBadParamsAndLeavesModelUntouched) {
  bt::TruckModel<double> model;
  model.sprung_mass_kg = 123.0;
  auto p = bt::default_truck<double>();
  p.roll_inertia_kgm2 = 0.0;
  bt::TruckField where = bt::TruckField::kNone;
  EXPECT_EQ(bt::build_truck(p, model, &where), bt::BuildStatus::kInvalidParams);
  EXPECT_EQ(where, bt::TruckField::kRollInertia);
  EXPECT_EQ(model.sprung_mass_kg, 123.0);
}

// The reference preloads are the static loads of a two-axle truck symmetric about
// x: front axle m_s g b / L, rear m_s g a / L, split evenly, plus each corner's
// unsprung weight (determinate here because the truck is symmetric).
TEST(TruckBuild, ReferencePreloadsMatchLeverRule) {
  bt::TruckModel<double> m;
  ASSERT_EQ(bt::build_truck(bt::default_truck<double>(), m, nullptr), bt::BuildStatus::kOk);
  const double g = 9.80665, ms = 5000.0, a = 2.58, b = 1.72, L = a + b;
  const double front_spring = ms * g * b / L / 2.0, rear_spring = ms * g * a / L / 2.0;
  EXPECT_NEAR(m.spring_preload_N[0], front_spring, 1e-9 * front_spring);
  EXPECT_NEAR(m.spring_preload_N[1], front_spring, 1e-9 * front_spring);
  EXPECT_NEAR(m.spring_preload_N[2], rear_spring, 1e-9 * rear_spring);
  EXPECT_NEAR(m.spring_preload_N[3], rear_spring, 1e-9 * rear_spring);
  EXPECT_NEAR(m.static_load_N[0], front_spring + 175.0 * g, 1e-9 * front_spring);
  EXPECT_NEAR(m.static_load_N[3], rear_spring + 275.0 * g, 1e-9 * rear_spring);
  EXPECT_DOUBLE_EQ(m.x_m[0], a);
  EXPECT_DOUBLE_EQ(m.x_m[2], -b);
  EXPECT_DOUBLE_EQ(m.y_m[0], 0.95);
  EXPECT_DOUBLE_EQ(m.y_m[3], -0.95);
  EXPECT_DOUBLE_EQ(m.vehicle_mass_kg, 5000.0 + 2 * 175.0 + 2 * 275.0);
}

TEST(TruckBuild, PolygonNormalsPointInside) {
  bt::TruckModel<double> m;
  ASSERT_EQ(bt::build_truck(bt::default_truck<double>(), m, nullptr), bt::BuildStatus::kOk);
  // The CG (origin) is inside: distance to front = a, rear = b, sides = t/2.
  const double d[4] = {2.58, 0.95, 1.72, 0.95};  // front, left, rear, right
  for (std::size_t e = 0; e < bt::kEdges; ++e) {
    EXPECT_NEAR(-m.edge_offset_m[e], d[e], 1e-12) << bt::edge_name(static_cast<bt::Edge>(e));
  }
}
