#pragma once
// The default boom held still on the default truck: a small wrapper for the truck
// tests that need the real boom's CG wrench (RNE, mount wrench, CG wrench).
#include <gtest/gtest.h>

#include "boomrt/dynamics/boom.hpp"
#include "boomrt/truck/truck.hpp"
#include "shipped_machines.hpp"

namespace boomrt::test {

using Q5 = VecN<double, 5>;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kG = 9.80665;
constexpr double kRatedKg = 159.0;

struct Boom {
  Model<double, 5> model;
  Data<double, 5> data;
  explicit Boom(double payload_kg) {
    EXPECT_TRUE(build_model(default_boom_params(payload_kg), model).ok());
  }
  // The held boom's wrench on the truck, gravity g given in truck axes.
  Wrench<double> cg_wrench(const Q5& q, const Vec3<double>& g_truck) {
    BaseMotion<double> base;
    base.gravity_mps2 = model.R_mount.transpose() * g_truck;
    const Q5 zero = Q5::Zero();
    rnea(model, data, q, zero, zero, base);
    return boomrt::cg_wrench(model, mount_wrench(data));
  }
};

inline Q5 pose(double turntable_deg, double lower_deg, double upper_deg, double extension_m,
               double bucket_deg) {
  Q5 q;
  q << turntable_deg * kDeg, lower_deg * kDeg, upper_deg * kDeg, extension_m, bucket_deg * kDeg;
  return q;
}

inline const Vec3<double> kLevel(0.0, 0.0, -kG);

}  // namespace boomrt::test
