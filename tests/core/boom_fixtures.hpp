#pragma once
// Booms for the core tests: the shipped configurations (shipped_machines.hpp) and random chains with products of inertia, oblique prismatic
// axes and every D-H parameter non-zero.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include <Eigen/Geometry>

#include "boomrt/dynamics/boom.hpp"
#include "shipped_machines.hpp"

namespace boomrt::test {

template <int N>
Model<double, N> make(const ModelParams<double, N>& p) {
  Model<double, N> m;
  const ModelStatus st = build_model(p, m);
  EXPECT_TRUE(st.ok()) << to_string(st.error) << " joint " << st.joint;
  return m;
}

inline Mat3<double> random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::Quaterniond qt(g(rng), g(rng), g(rng), g(rng));
  qt.normalize();
  return qt.toRotationMatrix();
}

// Symmetric positive-definite inertia with full products of inertia whose principal
// moments satisfy the triangle inequality with margin.
inline Mat3<double> random_inertia(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(0.3, 1.0);
  const double l1 = u(rng) * scale, l2 = u(rng) * scale;
  std::uniform_real_distribution<double> u3(std::abs(l1 - l2) * 1.05 + 1e-3 * scale, (l1 + l2) * 0.95);
  const double l3 = u3(rng);
  const Mat3<double> R = random_rotation(rng);
  return R * Eigen::Vector3d(l1, l2, l3).asDiagonal() * R.transpose();
}

// A chain of N joints whose joint at index `prismatic` slides along an oblique axis.
template <int N>
ModelParams<double, N> random_params(std::mt19937_64& rng, int prismatic = 2) {
  std::uniform_real_distribution<double> ang(-3.0, 3.0), len(-1.2, 1.2), mass(5.0, 300.0);
  std::normal_distribution<double> g(0.0, 1.0);
  ModelParams<double, N> p;
  for (int i = 0; i < N; ++i) {
    JointParams<double>& j = p.joints[static_cast<std::size_t>(i)];
    j.type = i == prismatic ? JointType::kPrismatic : JointType::kRevolute;
    j.dh = {ang(rng), len(rng), len(rng), ang(rng)};
    j.axis = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    j.q_min = -3.0;
    j.q_max = 3.0;
    j.body.mass_kg = mass(rng);
    j.body.com_m = Eigen::Vector3d(len(rng), len(rng), len(rng));
    j.body.inertia_com_kgm2 = random_inertia(rng, j.body.mass_kg * 0.2);
  }
  p.tool = {ang(rng), len(rng), len(rng), ang(rng)};
  p.payload.mass_kg = 120.0;
  p.payload.offset_m = Eigen::Vector3d(0.1, -0.2, 0.3);
  p.mount.position_m = Eigen::Vector3d(-1.1, 0.3, 0.4);
  p.mount.yaw_rad = 0.7;
  return p;
}

// A chain of N joints whose shapes are drawn from the cases RNE specialises on: a
// twist of 0, +pi/2, -pi/2 or any other angle, zero or non-zero d and theta, a body
// on its x axis with a diagonal inertia or a general one, and a prismatic joint (at
// index `prismatic`) with or without a rotation, sliding along x or an oblique axis.
template <int N>
ModelParams<double, N> shaped_params(std::mt19937_64& rng, int prismatic) {
  std::uniform_real_distribution<double> ang(-3.0, 3.0), len(-1.2, 1.2), mass(5.0, 300.0), u01(0.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 3);
  std::normal_distribution<double> g(0.0, 1.0);
  const double twists[3] = {0.0, M_PI / 2, -M_PI / 2};
  ModelParams<double, N> p = random_params<N>(rng, prismatic);
  for (int i = 0; i < N; ++i) {
    JointParams<double>& j = p.joints[static_cast<std::size_t>(i)];
    const int t = pick(rng);
    j.dh.alpha_rad = t < 3 ? twists[t] : ang(rng);
    if (u01(rng) < 0.5) j.dh.d_m = 0.0;
    if (u01(rng) < 0.5) j.dh.theta_rad = 0.0;
    if (u01(rng) < 0.5) j.axis = Eigen::Vector3d(1.0, 0.0, 0.0);
    if (i == prismatic && u01(rng) < 0.5) j.dh.alpha_rad = j.dh.theta_rad = 0.0;  // no rotation at all
    if (u01(rng) < 0.5) {
      j.body.com_m = Eigen::Vector3d(len(rng), 0.0, 0.0);
      const Eigen::Vector3d principal = j.body.inertia_com_kgm2.diagonal();  // not aliased
      j.body.inertia_com_kgm2 = principal.asDiagonal();
    }
  }
  // The payload sits on the last body's x axis half of the time.
  if (u01(rng) < 0.5) {
    p.tool = {0.0, len(rng), 0.0, 0.0};
    p.payload.offset_m = Eigen::Vector3d(len(rng), 0.0, 0.0);
  }
  return p;
}

// A state inside the joint limits (q), with velocities and accelerations of a size a
// boom reaches.
template <int N>
void random_state(std::mt19937_64& rng, const Model<double, N>& m, VecN<double, N>& q,
                  VecN<double, N>& qd, VecN<double, N>& qdd) {
  std::uniform_real_distribution<double> u01(0.0, 1.0), v(-1.0, 1.0), a(-2.0, 2.0);
  for (int i = 0; i < N; ++i) {
    const auto k = static_cast<std::size_t>(i);
    q[i] = m.q_min[k] + u01(rng) * (m.q_max[k] - m.q_min[k]);
    qd[i] = v(rng);
    qdd[i] = a(rng);
  }
}

inline double rel_err(double a, double b, double floor = 1.0) {
  return std::abs(a - b) / std::max(floor, std::abs(b));
}

template <typename A, typename B>
double rel_err_inf(const A& got, const B& ref) {
  const double scale = std::max(1.0, ref.cwiseAbs().maxCoeff());
  return (got - ref).cwiseAbs().maxCoeff() / scale;
}

}  // namespace boomrt::test
