#pragma once
// The default boom (config/f450_boom.toml, shipped_machines.hpp) and truck for
// the plant tests, plus variants: undamped truck, scaled truck, wide joint limits.
#include <gtest/gtest.h>

#include <cmath>

#include "boomrt/dynamics/boom.hpp"
#include "boomrt/sim/boom_truck_plant.hpp"
#include "boomrt/truck/truck.hpp"
#include "shipped_machines.hpp"

namespace boomrt::test {

using Q5 = VecN<double, 5>;
using Plant5 = sim::BoomTruckPlant<5>;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kRatedKg = 159.0;

inline Q5 pose(double turntable_deg, double lower_deg, double upper_deg, double extension_m,
               double bucket_deg) {
  Q5 q;
  q << turntable_deg * kDeg, lower_deg * kDeg, upper_deg * kDeg, extension_m, bucket_deg * kDeg;
  return q;
}

inline Model<double, 5> boom_model(double payload_kg = kRatedKg, bool wide_limits = false) {
  ModelParams<double, 5> p = default_boom_params(payload_kg);
  if (wide_limits) {
    for (auto& j : p.joints) {
      j.q_min = -1e3;
      j.q_max = 1e3;
    }
  }
  Model<double, 5> m;
  EXPECT_TRUE(build_model(p, m).ok());
  return m;
}

// The default truck; `scale` multiplies every mass, inertia and rate (the modes'
// frequencies stay, the body's response to the boom shrinks by 1/scale).
inline truck::TruckModel<double> truck_model(double scale = 1.0, bool damped = true) {
  truck::TruckParams<double> p = truck::default_truck<double>();
  p.sprung_mass_kg *= scale;
  p.roll_inertia_kgm2 *= scale;
  p.pitch_inertia_kgm2 *= scale;
  for (truck::AxleParams<double>* a : {&p.front, &p.rear}) {
    a->unsprung_mass_kg *= scale;
    a->spring_rate_Npm *= scale;
    a->tire_rate_Npm *= scale;
    a->damping_Nspm *= damped ? scale : 0.0;
    a->tire_damping_Nspm *= damped ? scale : 0.0;
  }
  truck::TruckModel<double> m;
  EXPECT_EQ(truck::build_truck(p, m, nullptr), truck::BuildStatus::kOk);
  return m;
}

inline sim::PlantConfig fixed_step(int substeps = 0) {
  sim::PlantConfig c;
  c.substeps = substeps;
  return c;
}

inline sim::PlantConfig dormand_prince(double rtol = 1e-8, double atol = 1e-9) {
  sim::PlantConfig c;
  c.integrator = sim::Integrator::kDormandPrince45;
  c.rtol = rtol;
  c.atol = atol;
  return c;
}

// A PD law with gravity compensation (fixed base, level) toward a set point,
// lightly damped so the boom swings: the same law for the plant and the references.
struct SwingController {
  Q5 target;
  Q5 kp = Q5(2.0e4, 6.0e4, 3.0e4, 6.0e3, 2.0e3);
  Q5 kd = Q5(2.0e3, 4.0e3, 2.0e3, 2.0e3, 1.0e2);
  Data<double, 5> data{};
  Q5 effort(const Model<double, 5>& boom, const Q5& q, const Q5& qd) {
    return gravity_torques(boom, data, q) + kp.cwiseProduct(target - q) - kd.cwiseProduct(qd);
  }
};

inline Q5 swing_start() { return pose(0, 30, 10, 0.3, -20); }
inline Q5 swing_target() { return pose(60, 45, 25, 0.5, -35); }

}  // namespace boomrt::test
