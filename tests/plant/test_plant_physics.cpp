// Physics of the coupled plant, each against something independent of it: energy,
// the core's quasi-static truck solve, the core's fixed-base forward dynamics, the
// total weight, Lagrangian reciprocity of the coupling, hard stops.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "plant_test_util.hpp"

namespace boomrt::test {
namespace {

using sim::PlantStatus;
using can::CommandMode;

// Reciprocity: the boom's joint force per unit body acceleration and the body's
// generalised force per unit joint acceleration are transposes (and the body block
// is symmetric) only if the base kinematics and the truck's generalised forces come
// from the same pose: a check of the coupling's Jacobian, at a moving state.
TEST(PlantCoupling, AugmentedMassMatrixIsSymmetric) {
  const Model<double, 5> boom = boom_model();
  const truck::TruckModel<double> truck = truck_model();
  sim::CoupledDynamics<5> dyn;
  dyn.bind(&boom, &truck, truck::gravity_in_truck(9.80665, 0.03, -0.02));
  sim::PlantState<5> y = sim::PlantState<5>::Zero();
  y.head<5>() = pose(70, 35, -10, 0.6, -20);
  y.segment<5>(5) << 0.4, -0.3, 0.5, 0.2, -0.7;
  using L = sim::StateLayout<5>;
  y[L::kTruck + 1] = 0.04;   // roll
  y[L::kTruck + 2] = -0.03;  // pitch
  y[L::kTruckRate + 1] = 0.2;
  y[L::kTruckRate + 2] = -0.15;
  dyn.assemble(y, Q5::Zero());
  const auto& A = dyn.augmented_matrix();
  const double asym = (A - A.transpose()).cwiseAbs().maxCoeff();
  std::printf("augmented mass matrix: max |A - A^T| = %.3e, max |A| = %.3e\n", asym, A.cwiseAbs().maxCoeff());
  EXPECT_LT(asym, 1e-10 * A.cwiseAbs().maxCoeff());
  // And the coupling is real: the joints feel the body's acceleration.
  EXPECT_GT((A.block<5, 3>(0, 5).cwiseAbs().maxCoeff()), 100.0);
}

// (a) Undamped truck, free joints with no stops, zero effort: the coupled system is
// conservative, so energy drifts only by RK4's truncation error, O(h^4).
TEST(PlantEnergy, ConservedWithUndampedTruckAndFreeJoints) {
  const Model<double, 5> boom = boom_model(kRatedKg, true);
  const truck::TruckModel<double> truck = truck_model(1.0, false);
  double drift[3] = {0, 0, 0};
  double swing_rad = 0;
  const int substeps[3] = {1, 2, 4};
  for (int r = 0; r < 3; ++r) {
    Plant5 plant;
    ASSERT_EQ(plant.configure(boom, truck, {}, fixed_step(substeps[r])), PlantStatus::kOk);
    plant.reset(pose(0, 30, -30, 0.4, 10));  // free joints: no limits
    sim::PlantState<5> y = plant.state();
    y[5] = 0.6;  // turntable slewing at 0.6 rad/s
    plant.set_state(y);
    const double e0 = plant.total_energy_J();
    double worst = 0;
    for (int k = 0; k < 2000; ++k) {
      ASSERT_EQ(plant.advance(Q5::Zero(), CommandMode::kEffort), PlantStatus::kOk);
      worst = std::max(worst, std::fabs(plant.total_energy_J() - e0));
    }
    drift[r] = worst;
    swing_rad = std::max(swing_rad, std::fabs(plant.sample().q[1] - 30 * kDeg));
    EXPECT_EQ(plant.counters().joint_limit_hits, 0u);
    std::printf("energy: %d substep(s)/ms, E0 = %.3f J, max |E - E0| over 2 s = %.3e J\n", substeps[r], e0,
                worst);
  }
  EXPECT_GT(swing_rad, 0.5);  // the lower boom really fell and swung (rad)
  EXPECT_LT(drift[0], 1e-2);
  EXPECT_LT(drift[1], drift[0] / 8.0);
  EXPECT_LT(drift[2], drift[1] / 8.0);
}

// (b) Boom locked at a pose, truck released from its boom-free reference state:
// the damped truck settles to the static equilibrium of reset() and to the core's
// quasi-static wheel loads for the same CG wrench.
TEST(PlantStatics, LockedBoomSettlesToQuasiStaticEquilibrium) {
  const Model<double, 5> boom = boom_model();
  const truck::TruckModel<double> truck = truck_model();
  Plant5 plant;
  ASSERT_EQ(plant.configure(boom, truck, {}, fixed_step()), PlantStatus::kOk);
  const Q5 q = pose(45, 30, 0, 0.6, -20);  // reaching out over the left front
  plant.reset(q);
  ASSERT_EQ(plant.status(), PlantStatus::kOk);
  const sim::PlantSample<5> rest = plant.sample();
  EXPECT_LT(rest.qdd.cwiseAbs().maxCoeff(), 1e-9);

  // Release the truck from the reference state (springs at their boom-free preload).
  sim::PlantState<5> y = plant.state();
  y.segment<14>(10).setZero();
  plant.set_state(y);
  // The roll mode with the boom out is slow (about 0.8 Hz) and lightly damped: 30 s.
  for (int k = 0; k < 30000; ++k) ASSERT_EQ(plant.advance(Q5::Zero(), CommandMode::kHold), PlantStatus::kOk);
  const sim::PlantSample<5>& s = plant.sample();
  EXPECT_EQ(s.q, q);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(s.wheel_loads.load_N[i], rest.wheel_loads.load_N[i], 0.5) << "corner " << i;
  }
  EXPECT_NEAR(s.truck.roll_rad, rest.truck.roll_rad, 1e-6);
  EXPECT_NEAR(s.truck.pitch_rad, rest.truck.pitch_rad, 1e-6);
  EXPECT_NEAR(s.truck.heave_m, rest.truck.heave_m, 1e-6);

  // The core's quasi-static solve for the plant's CG wrench: the same equilibrium to
  // second order in the body angles (the plant turns the boom's generalised forces
  // with the body exactly, the core's linear model does not).
  const truck::TruckAssessment<double> a = truck::assess_truck(truck, s.cg_wrench, 0.0, 0.0, {});
  ASSERT_EQ(a.status, truck::QuasiStaticStatus::kOk);
  const double angle2 = s.truck.roll_rad * s.truck.roll_rad + s.truck.pitch_rad * s.truck.pitch_rad;
  double worst = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    worst = std::max(worst, std::fabs(s.wheel_loads.load_N[i] - a.loads.load_N[i]));
  }
  std::printf("settled: roll %.5f rad, pitch %.5f rad; max |N - N_quasi_static| = %.4f N\n",
              s.truck.roll_rad, s.truck.pitch_rad, worst);
  EXPECT_LT(worst, 2e4 * std::max(angle2, 1e-12) + 1e-6);
  EXPECT_NEAR(s.truck.roll_rad, a.equilibrium.roll_rad, 5e-3 * angle2);
  EXPECT_NEAR(s.truck.pitch_rad, a.equilibrium.pitch_rad, 5e-3 * angle2);
  EXPECT_GT(std::fabs(s.truck.roll_rad), 1e-3);  // the boom really rolls the truck
  // At rest the centre of pressure of the loads is the one the wrench requires.
  EXPECT_NEAR(s.cop_margin_m, s.stability.cop_margin_m, 1e-3);
  EXPECT_FALSE(s.stability.tip_over);
  EXPECT_EQ(s.mode, CommandMode::kHold);
}

// (e) At rest the ground carries the whole weight: truck + boom + payload, normal
// to the ground (on a slope: its cos component).
TEST(PlantStatics, GroundLoadEqualsTotalWeightAtRest) {
  const Model<double, 5> boom = boom_model();
  const truck::TruckModel<double> truck = truck_model();
  const double total_kg = truck.vehicle_mass_kg + boom.total_mass_kg;
  for (const double slope : {0.0, 5.0 * kDeg}) {
    sim::PlantConfig c = fixed_step();
    c.slope_roll_rad = slope;
    Plant5 plant;
    ASSERT_EQ(plant.configure(boom, truck, {}, c), PlantStatus::kOk);
    plant.reset(pose(45, 40, 10, 0.5, -30));
    const double weight_N = total_kg * 9.80665 * std::cos(slope);
    EXPECT_NEAR(plant.sample().wheel_loads.total_N, weight_N, 1e-9 * weight_N);
    for (int k = 0; k < 500; ++k) plant.advance(Q5::Zero(), CommandMode::kHold);
    EXPECT_NEAR(plant.sample().wheel_loads.total_N, weight_N, 1e-9 * weight_N);
    EXPECT_LT(plant.sample().truck.heave_rate_mps, 1e-12);
  }
}

// (c) A truck a million times heavier and stiffer (same modes) barely moves, and
// the boom then follows the core's fixed-base forward dynamics under the same
// sampled PD law (RK4, two substeps per 1 ms period, for both).
TEST(PlantCoupling, VeryHeavyTruckGivesFixedBaseDynamics) {
  const Model<double, 5> boom = boom_model();
  Data<double, 5> data;
  SwingController pd{swing_target()};
  Q5 q = swing_start(), qd = Q5::Zero();
  for (int k = 0; k < 1000; ++k) {
    const Q5 effort = pd.effort(boom, q, qd);
    auto accel = [&](const Q5& x, const Q5& v) {
      forward_dynamics(boom, data, x, v, effort);
      return Q5(data.qdd);
    };
    const double h = 0.0005;
    for (int sub = 0; sub < 2; ++sub) {
      const Q5 a1 = accel(q, qd);
      const Q5 a2 = accel(q + 0.5 * h * qd, qd + 0.5 * h * a1);
      const Q5 a3 = accel(q + 0.5 * h * (qd + 0.5 * h * a1), qd + 0.5 * h * a2);
      const Q5 a4 = accel(q + h * (qd + 0.5 * h * a2), qd + h * a3);
      q += h * qd + h * h / 6.0 * (a1 + a2 + a3);
      qd += h / 6.0 * (a1 + 2 * a2 + 2 * a3 + a4);
    }
  }
  double diff[2] = {0, 0};
  const double scales[2] = {1e6, 1.0};
  for (int r = 0; r < 2; ++r) {
    Plant5 plant;
    ASSERT_EQ(plant.configure(boom, truck_model(scales[r]), {}, fixed_step(2)), PlantStatus::kOk);
    plant.reset(swing_start());
    SwingController law{swing_target()};
    for (int k = 0; k < 1000; ++k) {
      const sim::PlantSample<5>& s = plant.sample();
      ASSERT_EQ(plant.advance(law.effort(boom, s.q, s.qd), CommandMode::kEffort), PlantStatus::kOk);
    }
    diff[r] = (plant.sample().q - q).cwiseAbs().maxCoeff();
    EXPECT_EQ(plant.counters().joint_limit_hits, 0u);
    std::printf("truck x%.0e: max |q - q_fixed_base| after 1 s = %.3e\n", scales[r], diff[r]);
  }
  EXPECT_GT((q - swing_start()).cwiseAbs().maxCoeff(), 0.2);  // the boom moved
  EXPECT_LT(diff[0], 1e-6);
  EXPECT_GT(diff[1], 1e3 * diff[0]);  // the real truck does change the motion
}

// (f) A joint falling onto its stop: the hit is counted, the joint never goes past
// the stop, rests there, and the impact takes energy out.
class PlantStops : public ::testing::TestWithParam<sim::Integrator> {};

TEST_P(PlantStops, HardStopCountedWithoutPenetration) {
  const Model<double, 5> boom = boom_model();
  Plant5 plant;
  const sim::PlantConfig config = GetParam() == sim::Integrator::kFixedStep ? fixed_step() : dormand_prince();
  ASSERT_EQ(plant.configure(boom, truck_model(1.0, false), {}, config), PlantStatus::kOk);
  const Q5 q0 = pose(0, 8, 0, 0.0, -76);  // the bucket on its lower stop
  plant.reset(q0);
  // Hold every joint but the lower boom against gravity; the lower boom falls to 0.
  Data<double, 5> data;
  Q5 effort = gravity_torques(boom, data, q0);
  effort[1] = 0.0;
  const double e0 = plant.total_energy_J();
  bool hit = false;
  double energy_before_hit = 0, energy_after_hit = 0;
  for (int k = 0; k < 1500; ++k) {
    const double e_prev = plant.total_energy_J();
    ASSERT_EQ(plant.advance(effort, CommandMode::kEffort), PlantStatus::kOk);
    const sim::PlantSample<5>& s = plant.sample();
    for (int j = 0; j < 5; ++j) {
      ASSERT_GE(s.q[j], boom.q_min[static_cast<std::size_t>(j)]) << "joint " << j << " at period " << k;
      ASSERT_LE(s.q[j], boom.q_max[static_cast<std::size_t>(j)]) << "joint " << j << " at period " << k;
    }
    if (!hit && plant.counters().joint_limit_hits > 0) {
      hit = true;
      energy_before_hit = e_prev;
      energy_after_hit = plant.total_energy_J();
    }
  }
  const sim::PlantSample<5>& s = plant.sample();
  EXPECT_TRUE(hit);
  EXPECT_GE(plant.counters().joint_limit_hits, 1u);
  EXPECT_EQ(s.q[1], 0.0);
  EXPECT_EQ(s.qd[1], 0.0);
  EXPECT_EQ(s.qdd[1], 0.0);
  // The stop holds the lower boom up: its reaction is the holding torque.
  EXPECT_GT(s.effort_applied[1], 1e4);
  EXPECT_LT(energy_after_hit, energy_before_hit - 100.0);
  EXPECT_LT(plant.total_energy_J(), e0);
  std::printf("stop (%s): %llu hit(s), impact took %.1f J\n",
              GetParam() == sim::Integrator::kFixedStep ? "RK4" : "DP45",
              static_cast<unsigned long long>(plant.counters().joint_limit_hits),
              energy_before_hit - energy_after_hit);
}

INSTANTIATE_TEST_SUITE_P(BothIntegrators, PlantStops,
                         ::testing::Values(sim::Integrator::kFixedStep, sim::Integrator::kDormandPrince45));

// Valves closed: q frozen, rates zero, one lock event after effort mode, and the
// locked boom still rides the truck (its wrench moves with the body).
TEST(PlantLocks, HoldFreezesJointsWhileTruckMoves) {
  const Model<double, 5> boom = boom_model();
  Plant5 plant;
  ASSERT_EQ(plant.configure(boom, truck_model(), {}, fixed_step()), PlantStatus::kOk);
  const Q5 q0 = pose(0, 30, 10, 0.3, -20);
  plant.reset(q0);
  const Q5 push(20000, 0, 0, 0, 0);  // slew the turntable hard, then lock it
  for (int k = 0; k < 200; ++k) plant.advance(push, CommandMode::kEffort);
  EXPECT_GT(plant.sample().qd[0], 0.1);
  const Q5 q_lock = plant.sample().q;
  EXPECT_EQ(plant.counters().lock_events, 0u);
  double roll_min = 1, roll_max = -1;
  for (int k = 0; k < 500; ++k) {
    ASSERT_EQ(plant.advance(push, CommandMode::kHold), PlantStatus::kOk);
    EXPECT_EQ(plant.sample().q, q_lock);
    EXPECT_EQ(plant.sample().qd, Q5::Zero());
    roll_min = std::min(roll_min, plant.sample().truck.roll_rad);
    roll_max = std::max(roll_max, plant.sample().truck.roll_rad);
  }
  EXPECT_EQ(plant.counters().lock_events, 1u);
  EXPECT_GT(roll_max - roll_min, 1e-4);  // the truck rocked after the sudden stop
  for (int k = 0; k < 10; ++k) plant.advance(push, CommandMode::kDisabled);
  EXPECT_EQ(plant.counters().lock_events, 1u);  // kHold -> kDisabled: still locked
}

// kHold's one meaning (docs/can.md): valves locked, efforts ignored. Two plants from
// the same moving state, one sent large efforts in kHold and one zero, stay
// identical to the last bit, truck included: the efforts reach nothing.
TEST(PlantLocks, HoldIgnoresTheEffortsItIsSent) {
  const Model<double, 5> boom = boom_model();
  Plant5 sent_efforts;
  Plant5 sent_zero;
  for (Plant5* p : {&sent_efforts, &sent_zero}) {
    ASSERT_EQ(p->configure(boom, truck_model(), {}, fixed_step()), PlantStatus::kOk);
    p->reset(pose(0, 30, 10, 0.3, -20));
    for (int k = 0; k < 100; ++k) p->advance(Q5(20000, 5000, 0, 0, 0), CommandMode::kEffort);
  }
  const Q5 large(150000, -150000, 90000, -40000, 20000);
  for (int k = 0; k < 300; ++k) {
    ASSERT_EQ(sent_efforts.advance(large, CommandMode::kHold), PlantStatus::kOk);
    ASSERT_EQ(sent_zero.advance(Q5::Zero(), CommandMode::kHold), PlantStatus::kOk);
    ASSERT_EQ(sent_efforts.sample().q, sent_zero.sample().q) << "step " << k;
    ASSERT_EQ(sent_efforts.sample().truck.roll_rad, sent_zero.sample().truck.roll_rad) << "step " << k;
    ASSERT_EQ(sent_efforts.sample().truck.pitch_rad, sent_zero.sample().truck.pitch_rad) << "step " << k;
  }
  EXPECT_EQ(sent_efforts.sample().qd, Q5::Zero());
}

}  // namespace
}  // namespace boomrt::test

namespace boomrt::test {
namespace {

// The 4-joint boom (the paper's: the default boom without its extension) runs
// through the other compiled instantiation and conserves energy too.
TEST(PlantEnergy, FourJointBoomConservesEnergy) {
  const ModelParams<double, 5> p5 = default_boom_params(kRatedKg);
  ModelParams<double, 4> p4;
  const int from[4] = {0, 1, 2, 4};
  for (int j = 0; j < 4; ++j) p4.joints[static_cast<std::size_t>(j)] = p5.joints[static_cast<std::size_t>(from[j])];
  for (auto& j : p4.joints) {
    j.q_min = -1e3;
    j.q_max = 1e3;
  }
  p4.tool = p5.tool;
  p4.payload = p5.payload;
  p4.mount = p5.mount;
  Model<double, 4> boom;
  ASSERT_TRUE(build_model(p4, boom).ok());
  sim::BoomTruckPlant<4> plant;
  ASSERT_EQ(plant.configure(boom, truck_model(1.0, false), {}, fixed_step()), sim::PlantStatus::kOk);
  VecN<double, 4> q0;
  q0 << 0.0, 0.261799, 0.0, 0.0;  // the paper's Simulation 1 start
  plant.reset(q0);
  const double e0 = plant.total_energy_J();
  double worst = 0;
  for (int k = 0; k < 1000; ++k) {
    ASSERT_EQ(plant.advance(VecN<double, 4>::Zero(), can::CommandMode::kEffort), sim::PlantStatus::kOk);
    worst = std::max(worst, std::fabs(plant.total_energy_J() - e0));
  }
  EXPECT_GT(std::fabs(plant.sample().q[1] - q0[1]), 0.3);  // the boom fell
  EXPECT_LT(worst, 1e-3);
  std::printf("4-joint energy: max |E - E0| over 1 s = %.3e J\n", worst);
}

}  // namespace
}  // namespace boomrt::test
