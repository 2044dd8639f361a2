// Structural properties of the joint-space dynamics, each algorithm held against
// another: M symmetric positive definite, dM/dt - 2C skew, forward dynamics
// inverting RNE, gravity as the gradient of potential energy, energy conservation.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cstdio>
#include <random>

#include "boom_fixtures.hpp"

namespace boomrt::test {
namespace {

template <int N>
std::vector<ModelParams<double, N>> chains();

template <>
std::vector<ModelParams<double, 5>> chains<5>() {
  std::mt19937_64 rng(40);
  return {default_boom_params(), random_params<5>(rng, 1), random_params<5>(rng, 3)};
}

TEST(Properties, MassMatrixIsSymmetricPositiveDefinite) {
  for (const auto& p : chains<5>()) {
    const Model<double, 5> m = make(p);
    Data<double, 5> data;
    std::mt19937_64 rng(41);
    for (int s = 0; s < 1000; ++s) {
      VecN<double, 5> q, qd, qdd;
      random_state(rng, m, q, qd, qdd);
      const MatN<double, 5> M = mass_matrix(m, data, q);
      EXPECT_LE((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-12 * M.cwiseAbs().maxCoeff());
      Eigen::SelfAdjointEigenSolver<MatN<double, 5>> eig(M);
      EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
      // Kinetic energy from link velocities equals 1/2 qd^T M qd.
      EXPECT_LE(rel_err(kinetic_energy(m, data, q, qd), 0.5 * qd.dot(M * qd), 1e-6), 1e-12);
    }
  }
}

TEST(Properties, MassMatrixRateMinusTwoCoriolisIsSkewSymmetric) {
  for (const auto& p : chains<5>()) {
    const Model<double, 5> m = make(p);
    Data<double, 5> data;
    std::mt19937_64 rng(42);
    for (int s = 0; s < 300; ++s) {
      VecN<double, 5> q, qd, qdd;
      random_state(rng, m, q, qd, qdd);
      const double h = 1e-3;
      auto M_at = [&](double t) { return MatN<double, 5>(mass_matrix(m, data, VecN<double, 5>(q + qd * t))); };
      const MatN<double, 5> Md = (M_at(-2 * h) - 8 * M_at(-h) + 8 * M_at(h) - M_at(2 * h)) / (12 * h);
      const MatN<double, 5> C = coriolis_matrix(m, data, q, qd);
      const MatN<double, 5> Nm = Md - 2 * C;
      const double scale = std::max(1.0, Md.cwiseAbs().maxCoeff());
      EXPECT_LE((Nm + Nm.transpose()).cwiseAbs().maxCoeff() / scale, 1e-8) << "state " << s;
      // and C qd is RNE's velocity term.
      EXPECT_LE(rel_err_inf(VecN<double, 5>(C * qd), coriolis_torques(m, data, q, qd)), 1e-10);
    }
  }
}

TEST(Properties, ForwardDynamicsInvertsRnea) {
  for (const auto& p : chains<5>()) {
    const Model<double, 5> m = make(p);
    Data<double, 5> data;
    std::mt19937_64 rng(43);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int s = 0; s < 1000; ++s) {
      VecN<double, 5> q, qd, qdd;
      random_state(rng, m, q, qd, qdd);
      BaseMotion<double> base;
      if (s % 2 == 1) {  // half of the states on a moving, tilted base
        base.omega_radps = Vec3<double>(u(rng), u(rng), u(rng)) * 0.2;
        base.omega_dot_radps2 = Vec3<double>(u(rng), u(rng), u(rng));
        base.accel_mps2 = Vec3<double>(u(rng), u(rng), u(rng)) * 2;
        base.gravity_mps2 = gravity_in_frame0(9.80665, 0.1 * u(rng), 0.1 * u(rng), 0.0);
      }
      const VecN<double, 5> tau = rnea(m, data, q, qd, qdd, base);
      ASSERT_EQ(forward_dynamics(m, data, q, qd, tau, base), DynamicsStatus::kOk);
      EXPECT_LE(rel_err_inf(data.qdd, qdd), 1e-9) << "state " << s;
    }
  }
}

TEST(Properties, GravityTorquesAreTheGradientOfPotentialEnergy) {
  for (const auto& p : chains<5>()) {
    const Model<double, 5> m = make(p);
    Data<double, 5> data;
    std::mt19937_64 rng(44);
    const Vec3<double> g = gravity_in_frame0(9.80665, 0.05, -0.08, 0.3);
    for (int s = 0; s < 300; ++s) {
      VecN<double, 5> q, qd, qdd;
      random_state(rng, m, q, qd, qdd);
      VecN<double, 5> grad;
      const double h = 1e-3;
      for (int i = 0; i < 5; ++i) {
        auto V = [&](double t) {
          VecN<double, 5> qt = q;
          qt[i] += t;
          return potential_energy(m, data, qt, g);
        };
        grad[i] = (V(-2 * h) - 8 * V(-h) + 8 * V(h) - V(2 * h)) / (12 * h);
      }
      const VecN<double, 5> tau_g = gravity_torques(m, data, q, g);
      EXPECT_LE(rel_err_inf(tau_g, grad), 1e-8) << "state " << s;
    }
  }
}

TEST(Properties, FreeMotionWithoutGravityConservesEnergyUnderRk4) {
  const ModelParams<double, 5> p = default_boom_params();
  const Model<double, 5> m = make(p);
  Data<double, 5> data;
  BaseMotion<double> base;
  base.gravity_mps2.setZero();
  const VecN<double, 5> zero = VecN<double, 5>::Zero();
  auto accel = [&](const VecN<double, 5>& q, const VecN<double, 5>& qd) {
    EXPECT_EQ(forward_dynamics(m, data, q, qd, zero, base), DynamicsStatus::kOk);
    return VecN<double, 5>(data.qdd);
  };
  VecN<double, 5> q, qd;
  q << 0.2, 0.5, 0.3, 0.4, 0.2;
  qd << 0.8, -0.5, 0.7, 0.3, -0.9;
  const double e0 = kinetic_energy(m, data, q, qd);
  double worst = 0;
  for (const double dt : {4e-3, 2e-3, 1e-3}) {
    VecN<double, 5> x = q, v = qd;
    const int steps = static_cast<int>(2.0 / dt);
    double drift = 0;
    for (int k = 0; k < steps; ++k) {
      const VecN<double, 5> a1 = accel(x, v);
      const VecN<double, 5> v1 = v;
      const VecN<double, 5> a2 = accel(x + 0.5 * dt * v1, v + 0.5 * dt * a1);
      const VecN<double, 5> v2 = v + 0.5 * dt * a1;
      const VecN<double, 5> a3 = accel(x + 0.5 * dt * v2, v + 0.5 * dt * a2);
      const VecN<double, 5> v3 = v + 0.5 * dt * a2;
      const VecN<double, 5> a4 = accel(x + dt * v3, v + dt * a3);
      const VecN<double, 5> v4 = v + dt * a3;
      x += dt / 6 * (v1 + 2 * v2 + 2 * v3 + v4);
      v += dt / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
      drift = std::max(drift, std::abs(kinetic_energy(m, data, x, v) - e0) / e0);
    }
    std::printf("RK4 dt=%g s over 2 s: worst relative energy drift %.3e\n", dt, drift);
    RecordProperty("energy_drift_dt_" + std::to_string(dt), std::to_string(drift));
    if (dt == 1e-3) worst = drift;
    EXPECT_LT(drift, dt == 1e-3 ? 1e-9 : 1e-6);
  }
  EXPECT_GT(e0, 1.0);
  EXPECT_LT(worst, 1e-9);
}

TEST(Properties, FloatModelTracksTheDoubleModel) {
  const ModelParams<double, 5> pd = default_boom_params();
  ModelParams<float, 5> pf;
  for (std::size_t i = 0; i < 5; ++i) {
    const JointParams<double>& j = pd.joints[i];
    JointParams<float>& f = pf.joints[i];
    f.type = j.type;
    f.dh = {float(j.dh.alpha_rad), float(j.dh.a_m), float(j.dh.d_m), float(j.dh.theta_rad)};
    f.axis = j.axis.cast<float>();
    f.q_min = float(j.q_min);
    f.q_max = float(j.q_max);
    f.body.mass_kg = float(j.body.mass_kg);
    f.body.com_m = j.body.com_m.cast<float>();
    f.body.inertia_com_kgm2 = j.body.inertia_com_kgm2.cast<float>();
  }
  pf.tool = {float(pd.tool.alpha_rad), float(pd.tool.a_m), float(pd.tool.d_m), float(pd.tool.theta_rad)};
  pf.payload.mass_kg = float(pd.payload.mass_kg);
  pf.mount.position_m = pd.mount.position_m.cast<float>();
  Model<float, 5> mf;
  ASSERT_TRUE(build_model(pf, mf).ok());
  const Model<double, 5> md = make(pd);
  Data<float, 5> df;
  Data<double, 5> dd;
  std::mt19937_64 rng(45);
  for (int s = 0; s < 200; ++s) {
    VecN<double, 5> q, qd, qdd;
    random_state(rng, md, q, qd, qdd);
    const VecN<float, 5> tf = rnea(mf, df, VecN<float, 5>(q.cast<float>()), VecN<float, 5>(qd.cast<float>()),
                                   VecN<float, 5>(qdd.cast<float>()));
    const VecN<double, 5> td = rnea(md, dd, q, qd, qdd);
    EXPECT_LE(rel_err_inf(VecN<double, 5>(tf.cast<double>()), td), 1e-4);
  }
}

}  // namespace
}  // namespace boomrt::test
