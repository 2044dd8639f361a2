// The plant's integrators and its interface: fixed-step RK4 against Dormand-Prince
// 5(4), configuration checks, rejected inputs, no heap in advance().
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "alloc_counter.hpp"
#include "plant_test_util.hpp"

namespace boomrt::test {
namespace {

using can::CommandMode;
using sim::PlantStatus;

// PD with constant gravity feed-forward toward a set point: the boom swings under
// gravity, lightly damped, with the truck coupled.
struct SwingRun {
  Q5 q, qd;
  truck::WheelLoads<double> loads;
  sim::PlantCounters counters;
};

SwingRun run_swing(const sim::PlantConfig& config, double duration_s) {
  const Model<double, 5> boom = boom_model();
  Plant5 plant;
  EXPECT_EQ(plant.configure(boom, truck_model(), {}, config), PlantStatus::kOk);
  plant.reset(swing_start());
  SwingController pd{swing_target()};
  const int periods = static_cast<int>(std::lround(duration_s / config.control_period_s));
  for (int k = 0; k < periods; ++k) {
    const sim::PlantSample<5>& s = plant.sample();
    EXPECT_EQ(plant.advance(pd.effort(boom, s.q, s.qd), CommandMode::kEffort), PlantStatus::kOk);
  }
  EXPECT_EQ(plant.counters().joint_limit_hits, 0u);
  return {plant.sample().q, plant.sample().qd, plant.sample().wheel_loads, plant.counters()};
}

double max_load_diff(const truck::WheelLoads<double>& a, const truck::WheelLoads<double>& b) {
  double d = 0;
  for (std::size_t i = 0; i < 4; ++i) d = std::max(d, std::fabs(a.load_N[i] - b.load_N[i]));
  return d;
}

// (d) RK4 at the automatic substep count (1 per ms for the default truck) and
// Dormand-Prince at ode45's tolerances (1e-8, 1e-9) against a converged reference
// (RK4 at 32 substeps, h = 31 us), over 2 s of the boom swinging on the truck.
TEST(PlantIntegrators, FixedStepMatchesDormandPrinceOnSwing) {
  const SwingRun ref = run_swing(fixed_step(32), 2.0);
  const SwingRun rk = run_swing(fixed_step(), 2.0);
  const SwingRun rk4x = run_swing(fixed_step(4), 2.0);
  const SwingRun dp = run_swing(dormand_prince(), 2.0);
  const SwingRun dp_tight = run_swing(dormand_prince(1e-12, 1e-13), 2.0);
  auto dq = [&](const SwingRun& r) { return (r.q - ref.q).cwiseAbs().maxCoeff(); };
  auto dqd = [&](const SwingRun& r) { return (r.qd - ref.qd).cwiseAbs().maxCoeff(); };
  auto dn = [&](const SwingRun& r) { return max_load_diff(r.loads, ref.loads); };
  std::printf("swing 2 s against RK4 x32: max |dq| [rad or m], |dqd|, |dN| [N]\n");
  std::printf("  RK4 x1 (auto)      %.3e %.3e %.3e\n", dq(rk), dqd(rk), dn(rk));
  std::printf("  RK4 x4             %.3e %.3e %.3e\n", dq(rk4x), dqd(rk4x), dn(rk4x));
  std::printf("  DP45 1e-8/1e-9     %.3e %.3e %.3e  (%llu steps accepted, %llu rejected)\n", dq(dp), dqd(dp),
              dn(dp), static_cast<unsigned long long>(dp.counters.dp_accepted),
              static_cast<unsigned long long>(dp.counters.dp_rejected));
  std::printf("  DP45 1e-12/1e-13   %.3e %.3e %.3e  (%llu steps accepted, %llu rejected)\n", dq(dp_tight),
              dqd(dp_tight), dn(dp_tight), static_cast<unsigned long long>(dp_tight.counters.dp_accepted),
              static_cast<unsigned long long>(dp_tight.counters.dp_rejected));
  EXPECT_GT((rk.q - swing_start()).cwiseAbs().maxCoeff(), 0.2);  // it moved
  EXPECT_LT(dq(rk), 1e-9);
  EXPECT_LT(dn(rk), 1e-3);
  EXPECT_LT(dq(dp), 1e-9);
  EXPECT_LT(dq(dp_tight), 1e-11);
  EXPECT_LT(dq(rk4x), dq(rk) / 16.0);  // fourth order
  EXPECT_GE(dp.counters.dp_accepted, 2000u);
  EXPECT_EQ(rk.counters.substeps, 2000u);
}

TEST(PlantIntegrators, DefaultTruckNeedsOneSubstepPerMillisecond) {
  Plant5 plant;
  ASSERT_EQ(plant.configure(boom_model(), truck_model(), {}, fixed_step()), PlantStatus::kOk);
  // Rear wheel hop: (12.5 kN s/m) / 275 kg + sqrt(1.78 MN/m / 275 kg) = 45.5 + 80.5 1/s.
  EXPECT_NEAR(plant.fastest_mode_radps(), 12500.0 / 275.0 + std::sqrt(1780e3 / 275.0), 1e-9);
  EXPECT_EQ(plant.substeps(), 1);
  // Ten times the tire rate needs more.
  truck::TruckParams<double> p = truck::default_truck<double>();
  p.rear.tire_rate_Npm *= 10;
  p.front.tire_rate_Npm *= 10;
  truck::TruckModel<double> stiff;
  ASSERT_EQ(truck::build_truck(p, stiff, nullptr), truck::BuildStatus::kOk);
  ASSERT_EQ(plant.configure(boom_model(), stiff, {}, fixed_step()), PlantStatus::kOk);
  EXPECT_EQ(plant.substeps(), static_cast<int>(std::ceil(1e-3 * plant.fastest_mode_radps() / Plant5::kMaxStepTimesRate)));
  EXPECT_GT(plant.substeps(), 1);
}

// (g) Bad configurations are refused and name the field.
TEST(PlantConfig, BadConfigRefused) {
  const Model<double, 5> boom = boom_model();
  const truck::TruckModel<double> truck = truck_model();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    sim::PlantConfig config;
    sim::PlantConfigField field;
  };
  Case cases[7];
  cases[0].config.control_period_s = 0;
  cases[0].field = sim::PlantConfigField::kControlPeriod;
  cases[1].config.control_period_s = nan;
  cases[1].field = sim::PlantConfigField::kControlPeriod;
  cases[2].config.substeps = -1;
  cases[2].field = sim::PlantConfigField::kSubsteps;
  cases[3].config.rtol = 0;
  cases[3].field = sim::PlantConfigField::kTolerances;
  cases[4].config.atol = -1e-9;
  cases[4].field = sim::PlantConfigField::kTolerances;
  cases[5].config.slope_roll_rad = nan;
  cases[5].field = sim::PlantConfigField::kSlope;
  cases[6].config.slope_pitch_rad = 1.0;
  cases[6].field = sim::PlantConfigField::kSlope;
  for (const Case& c : cases) {
    Plant5 plant;
    EXPECT_EQ(plant.configure(boom, truck, {}, c.config), PlantStatus::kBadConfig);
    EXPECT_EQ(plant.config_error(), c.field) << sim::plant_config_field_name(c.field);
    plant.reset(Q5::Zero());
    EXPECT_EQ(plant.status(), PlantStatus::kBadConfig);
    EXPECT_EQ(plant.advance(Q5::Zero(), CommandMode::kEffort), PlantStatus::kBadConfig);
  }
  Plant5 plant;
  truck::StabilityThresholds<double> thr;
  thr.min_cop_margin_m = -1;
  EXPECT_EQ(plant.configure(boom, truck, thr, {}), PlantStatus::kBadConfig);
  EXPECT_EQ(plant.config_error(), sim::PlantConfigField::kThresholds);
  truck::TruckModel<double> no_mass = truck;
  no_mass.sprung_mass_kg = 0;
  EXPECT_EQ(plant.configure(boom, no_mass, {}, {}), PlantStatus::kBadConfig);
  EXPECT_EQ(plant.config_error(), sim::PlantConfigField::kTruckModel);
  truck::TruckModel<double> negative_damping = truck;
  negative_damping.damping_Nspm[2] = -1;
  EXPECT_EQ(plant.configure(boom, negative_damping, {}, {}), PlantStatus::kBadConfig);
  Model<double, 5> moon = boom;
  moon.gravity_mps2 = 1.62;
  EXPECT_EQ(plant.configure(moon, truck, {}, {}), PlantStatus::kBadConfig);
  EXPECT_EQ(plant.config_error(), sim::PlantConfigField::kGravityMismatch);
  // Before any configure: nothing runs.
  Plant5 fresh;
  EXPECT_EQ(fresh.advance(Q5::Zero(), CommandMode::kEffort), PlantStatus::kBadConfig);
  // A good configure after a bad one works.
  EXPECT_EQ(plant.configure(boom, truck, {}, {}), PlantStatus::kOk);
  EXPECT_EQ(plant.config_error(), sim::PlantConfigField::kNone);
}

TEST(PlantInputs, NonFiniteEffortRejectedAndCounted) {
  Plant5 plant;
  ASSERT_EQ(plant.configure(boom_model(), truck_model(), {}, {}), PlantStatus::kOk);
  plant.reset(pose(0, 30, 10, 0.3, -20));
  const sim::PlantState<5> before = plant.state();
  Q5 bad = Q5::Zero();
  bad[2] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(plant.advance(bad, CommandMode::kEffort), PlantStatus::kNonFinite);
  EXPECT_EQ(plant.counters().rejected_inputs, 1u);
  EXPECT_EQ(plant.counters().periods, 0u);
  EXPECT_EQ(plant.state(), before);
  // In hold the efforts are ignored, so they may be anything.
  EXPECT_EQ(plant.advance(bad, CommandMode::kHold), PlantStatus::kOk);
  EXPECT_EQ(plant.advance(Q5::Zero(), static_cast<CommandMode>(7)), PlantStatus::kNonFinite);
  EXPECT_EQ(plant.counters().rejected_inputs, 2u);
  // A boom that cannot stand: no equilibrium at reset.
  Plant5 heavy;
  ASSERT_EQ(heavy.configure(boom_model(20000.0), truck_model(), {}, {}), PlantStatus::kOk);
  heavy.reset(pose(90, 0, 0, 1.2, 0));
  EXPECT_EQ(heavy.status(), PlantStatus::kTruckOutOfRange);
}

TEST(PlantRealTime, AdvanceDoesNotAllocate) {
  for (const sim::PlantConfig& c : {fixed_step(), dormand_prince()}) {
    Plant5 plant;
    ASSERT_EQ(plant.configure(boom_model(), truck_model(), {}, c), PlantStatus::kOk);
    plant.reset(pose(0, 8, 0, 0.0, 0));
    AllocationScope scope;
    for (int k = 0; k < 300; ++k) plant.advance(Q5(500, 0, 0, 0, 0), CommandMode::kEffort);
    for (int k = 0; k < 10; ++k) plant.advance(Q5::Zero(), CommandMode::kHold);
    EXPECT_EQ(scope.allocations(), 0u);
    EXPECT_GE(plant.counters().joint_limit_hits, 1u);  // the stop path ran too
  }
}

}  // namespace
}  // namespace boomrt::test
