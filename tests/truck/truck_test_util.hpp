#pragma once
// Helpers shared by the truck tests: the default model and the whole-vehicle
// balance of the applied loads, written from the parameters (not from TruckModel).
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Core>

#include "boomrt/truck/truck.hpp"

namespace boomrt::test {

inline truck::TruckModel<double> default_truck_model() {
  truck::TruckModel<double> m;
  truck::TruckField where = truck::TruckField::kNone;
  EXPECT_EQ(truck::build_truck(truck::default_truck<double>(), m, &where), truck::BuildStatus::kOk);
  return m;
}

// The truck's linear stiffness over (heave, roll, pitch, the four unsprung heights),
// assembled from the parameters: per corner the spring's 1/2 k_s (z_u - J q)^2 and the
// tire's 1/2 k_t z_u^2.
inline Eigen::Matrix<double, 7, 7> reference_stiffness(const truck::TruckParams<double>& p) {
  using Vec7 = Eigen::Matrix<double, 7, 1>;
  Eigen::Matrix<double, 7, 7> K = Eigen::Matrix<double, 7, 7>::Zero();
  const double a = p.cg_to_front_axle_m, b = p.cg_to_rear_axle_m;
  const double x[4] = {a, a, -b, -b};
  const double y[4] = {p.front.track_m / 2, -p.front.track_m / 2, p.rear.track_m / 2, -p.rear.track_m / 2};
  for (int i = 0; i < 4; ++i) {
    const truck::AxleParams<double>& ax = i < 2 ? p.front : p.rear;
    Vec7 d = Vec7::Zero();  // spring deflection z_u - J q
    d(0) = -1.0;
    d(1) = -y[i];
    d(2) = x[i];
    d(3 + i) = 1.0;
    K += ax.spring_rate_Npm * d * d.transpose();
    K(3 + i, 3 + i) += ax.tire_rate_Npm;
  }
  return K;
}

// What the four ground loads must add up to (sum N, sum y N, sum x N) for the whole
// vehicle (sprung + unsprung) to balance the boom's CG wrench on a slope: vertical
// force, and moments about the CG's x and y axes with the tires' horizontal
// reactions acting at the ground, cg_height below the CG.
struct LoadBalance {
  double sum_N, sum_y_N, sum_x_N;
};

inline LoadBalance required_balance(const truck::TruckParams<double>& p, const Wrench<double>& w,
                                    const Vec3<double>& g) {
  const double mf = p.front.unsprung_mass_kg, mr = p.rear.unsprung_mass_kg;
  const double mv = p.sprung_mass_kg + 2.0 * mf + 2.0 * mr;
  const double h = p.cg_height_m;
  // Unsprung weights at (+-t/2, a) and (+-t/2, -b): their y moments cancel.
  const double sum_x_mu = 2.0 * mf * p.cg_to_front_axle_m - 2.0 * mr * p.cg_to_rear_axle_m;
  LoadBalance b;
  b.sum_N = -w.force_N.z() - mv * g.z();
  b.sum_y_N = -w.moment_Nm.x() + h * (w.force_N.y() + p.sprung_mass_kg * g.y());
  b.sum_x_N = w.moment_Nm.y() + h * (w.force_N.x() + p.sprung_mass_kg * g.x()) - g.z() * sum_x_mu;
  return b;
}

}  // namespace boomrt::test
