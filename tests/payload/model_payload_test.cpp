// Setting a built model's payload (dynamics/model_payload.hpp) against building the
// model with that payload from its parameters: the same RNE, gravity torques and
// masses at random states, and no drift when the payload is set many times.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "boomrt/dynamics/boom.hpp"
#include "boomrt/dynamics/model_payload.hpp"
#include "boomrt/machine_file/machine_config.hpp"
#include "shipped_machines.hpp"

namespace boomrt::test {
namespace {

constexpr int kN = 5;
using Vec5 = VecN<double, kN>;

ModelParams<double, kN> machine_params() { return test::default_boom_params(); }

Model<double, kN> built_with(const PayloadParams<double>& pl) {
  ModelParams<double, kN> p = machine_params();
  p.payload = pl;
  Model<double, kN> m;
  EXPECT_TRUE(build_model(p, m).ok());
  return m;
}

void expect_same_dynamics(const Model<double, kN>& a, const Model<double, kN>& b, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Data<double, kN> da;
  Data<double, kN> db;
  for (int k = 0; k < 50; ++k) {
    Vec5 q, qd, qdd;
    for (int i = 0; i < kN; ++i) {
      q[i] = 1.5 * u(rng);
      qd[i] = u(rng);
      qdd[i] = 2.0 * u(rng);
    }
    q[3] = 0.6 + 0.6 * u(rng);  // the extension, inside its stroke
    BaseMotion<double> base = BaseMotion<double>::fixed(a.gravity_mps2);
    base.omega_radps = Vec3<double>(0.1 * u(rng), 0.1 * u(rng), 0.2 * u(rng));
    const Vec5 ta = rnea(a, da, q, qd, qdd, base);
    const Vec5 tb = rnea(b, db, q, qd, qdd, base);
    const double scale = 1.0 + ta.cwiseAbs().maxCoeff();
    EXPECT_LE((ta - tb).cwiseAbs().maxCoeff(), 1e-9 * scale);
    const Wrench<double> wa = mount_wrench(da);
    const Wrench<double> wb = mount_wrench(db);
    EXPECT_LE((wa.force_N - wb.force_N).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + wa.force_N.norm()));
    EXPECT_LE((wa.moment_Nm - wb.moment_Nm).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + wa.moment_Nm.norm()));
  }
}

TEST(ModelPayload, SetPayloadMatchesAModelBuiltWithIt) {
  std::mt19937_64 rng(7);
  PayloadParams<double> nominal;
  nominal.mass_kg = 159.0;
  nominal.offset_m = Vec3<double>(0.1, -0.05, 0.2);
  const Model<double, kN> machine = built_with(nominal);
  const RigidBody<double> unloaded = unloaded_last_body(machine);
  for (const double m : {0.0, 80.0, 300.0, 450.0, 1200.0}) {
    PayloadParams<double> pl;
    pl.mass_kg = m;
    pl.offset_m = Vec3<double>(-0.2, 0.3, 0.05);
    Model<double, kN> set = machine;
    set_payload(set, unloaded, pl);
    const Model<double, kN> built = built_with(pl);
    SCOPED_TRACE(m);
    EXPECT_NEAR(set.total_mass_kg, built.total_mass_kg, 1e-9);
    EXPECT_NEAR(set.mass_kg[kN - 1], built.mass_kg[kN - 1], 1e-9);
    EXPECT_EQ(set.payload.mass_kg, m);
    expect_same_dynamics(set, built, rng);
  }
}

TEST(ModelPayload, SettingItEveryTickDoesNotDrift) {
  std::mt19937_64 rng(11);
  PayloadParams<double> nominal;
  nominal.mass_kg = 159.0;
  const Model<double, kN> machine = built_with(nominal);
  const RigidBody<double> unloaded = unloaded_last_body(machine);
  Model<double, kN> m = machine;
  std::uniform_real_distribution<double> u(0.0, 500.0);
  for (int k = 0; k < 100000; ++k) {
    PayloadParams<double> pl;
    pl.mass_kg = u(rng);
    set_payload(m, unloaded, pl);
  }
  set_payload(m, unloaded, nominal);
  EXPECT_NEAR(m.mass_kg[kN - 1], machine.mass_kg[kN - 1], 1e-9);
  EXPECT_NEAR(m.total_mass_kg, machine.total_mass_kg, 1e-9);
  expect_same_dynamics(m, machine, rng);
}

TEST(ModelPayload, NegativeMassIsTakenAsNone) {
  PayloadParams<double> nominal;
  nominal.mass_kg = 159.0;
  const Model<double, kN> machine = built_with(nominal);
  Model<double, kN> m = machine;
  PayloadParams<double> negative;
  negative.mass_kg = -3.0;
  set_payload(m, unloaded_last_body(machine), negative);
  EXPECT_EQ(m.payload.mass_kg, 0.0);
  std::mt19937_64 rng(3);
  expect_same_dynamics(m, built_with(PayloadParams<double>{}), rng);
}

}  // namespace
}  // namespace boomrt::test
