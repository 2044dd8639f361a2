// The boom's wrench on the truck checked without RNE: the rate of change of the
// whole boom's linear and angular momentum, from finite differences of forward
// kinematics along q(t) = q + qd t + qdd t^2 / 2, minus its weight.
#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "boom_fixtures.hpp"

namespace boomrt::test {
namespace {

// Fourth-order central difference of f at 0.
template <typename T>
T derivative(const std::function<T(double)>& f, double h) {
  return (f(-2 * h) - 8 * f(-h) + 8 * f(h) - f(2 * h)) / (12 * h);
}

struct Pose {
  std::array<Vec3<double>, 5> com;
  std::array<Mat3<double>, 5> R;
};

Vec3<double> vee(const Mat3<double>& w) { return Vec3<double>(w(2, 1), w(0, 2), w(1, 0)); }

TEST(MomentumBalance, MountWrenchEqualsWeightMinusMomentumRate) {
  for (int which = 0; which < 2; ++which) {
    std::mt19937_64 rng(20 + static_cast<unsigned>(which));
    const ModelParams<double, 5> p = which == 0 ? default_boom_params() : random_params<5>(rng, 3);
    const Model<double, 5> m = make(p);
    Data<double, 5> data;
    const Vec3<double> g(0, 0, -p.gravity_mps2);
    for (int s = 0; s < 200; ++s) {
      VecN<double, 5> q, qd, qdd;
      random_state(rng, m, q, qd, qdd);
      auto pose_at = [&](double t) {
        const VecN<double, 5> qt = q + qd * t + qdd * (0.5 * t * t);
        forward_kinematics(m, data, qt);
        Pose pose;
        for (std::size_t i = 0; i < 5; ++i) {
          pose.com[i] = data.com0_m[i];
          pose.R[i] = data.R0[i];
        }
        return pose;
      };
      const double h = 1e-3;
      // Linear and angular momentum (about frame 0's fixed origin) at time t, with
      // velocities from differences of positions and orientations.
      auto momentum = [&](double t) {
        Eigen::Matrix<double, 6, 1> L = Eigen::Matrix<double, 6, 1>::Zero();
        const Pose p2m = pose_at(t - 2 * h), p1m = pose_at(t - h), p1p = pose_at(t + h),
                   p2p = pose_at(t + 2 * h), p0 = pose_at(t);
        for (std::size_t i = 0; i < 5; ++i) {
          const Vec3<double> v =
              (p2m.com[i] - 8 * p1m.com[i] + 8 * p1p.com[i] - p2p.com[i]) / (12 * h);
          const Mat3<double> Rd = (p2m.R[i] - 8 * p1m.R[i] + 8 * p1p.R[i] - p2p.R[i]) / (12 * h);
          const Vec3<double> w = vee(Rd * p0.R[i].transpose());
          const Mat3<double> I = p0.R[i] * m.inertia_com_kgm2[i] * p0.R[i].transpose();
          L.head<3>() += m.mass_kg[i] * v;
          L.tail<3>() += p0.com[i].cross(m.mass_kg[i] * v) + I * w;
        }
        return L;
      };
      const Eigen::Matrix<double, 6, 1> dL =
          derivative<Eigen::Matrix<double, 6, 1>>(momentum, 2e-3);
      const Pose p0 = pose_at(0);
      Vec3<double> weight_moment = Vec3<double>::Zero();
      for (std::size_t i = 0; i < 5; ++i) weight_moment += p0.com[i].cross(m.mass_kg[i] * g);
      // Truck on boom = momentum rate minus weight; boom on truck is its opposite.
      const Vec3<double> f_expected = -(dL.head<3>() - m.total_mass_kg * g);
      const Vec3<double> n_expected = -(dL.tail<3>() - weight_moment);

      rnea(m, data, q, qd, qdd);
      const Wrench<double> w = mount_wrench(data);
      const double fscale = m.total_mass_kg * p.gravity_mps2;
      EXPECT_LE((w.force_N - f_expected).norm() / fscale, 1e-7) << "state " << s;
      EXPECT_LE((w.moment_Nm - n_expected).norm() / (fscale * 5.0), 1e-7) << "state " << s;
    }
  }
}

TEST(MomentumBalance, CgWrenchMovesTheMountWrenchByTheFullOffset) {
  const ModelParams<double, 5> p = default_boom_params();
  const Model<double, 5> m = make(p);
  Data<double, 5> data;
  VecN<double, 5> q;
  q << 0.3, 0.6, 0.2, 0.5, 0.1;
  rnea(m, data, q, VecN<double, 5>::Zero().eval(), VecN<double, 5>::Zero().eval());
  const Wrench<double> mw = mount_wrench(data);
  const Wrench<double> cg = cg_wrench(m, mw);
  // Static boom: the force is the weight, the CG moment is that of the weight acting
  // at the boom's centre of mass, located in truck axes.
  forward_kinematics(m, data, q);
  const Vec3<double> com_truck = p.mount.position_m + m.R_mount * boom_com(m, data);
  const Vec3<double> weight(0, 0, -m.total_mass_kg * p.gravity_mps2);
  EXPECT_NEAR((cg.force_N - weight).norm(), 0.0, 1e-9);
  EXPECT_NEAR((cg.moment_Nm - com_truck.cross(weight)).norm(), 0.0, 1e-8);
  // With the default mount 1.2 m behind the CG, the boom's weight pitches the
  // truck's nose up less than it pitches the mount.
  EXPECT_LT(cg.moment_Nm.y(), mw.moment_Nm.y());
}

TEST(MomentumBalance, CgWrenchOfAStaticBoomIsItsWeightAtItsCentreOfMass) {
  // A random boom on a yawed mount with a full 3-D offset (random_params: yaw 0.7 rad,
  // mount at (-1.1, 0.3, 0.4) m), on a truck whose gravity is tilted by a slope.
  std::mt19937_64 rng(23);
  const ModelParams<double, 5> p = random_params<5>(rng, 3);
  const Model<double, 5> m = make(p);
  Data<double, 5> data;
  const Vec3<double> g_truck(0.6, -0.4, -9.77);
  BaseMotion<double> base;
  base.gravity_mps2 = m.R_mount.transpose() * g_truck;
  const VecN<double, 5> zero = VecN<double, 5>::Zero();
  for (int s = 0; s < 50; ++s) {
    VecN<double, 5> q, qd, qdd;
    random_state(rng, m, q, qd, qdd);
    rnea(m, data, q, zero, zero, base);
    const Wrench<double> cg = cg_wrench(m, mount_wrench(data));
    forward_kinematics(m, data, q);
    const Vec3<double> com_truck = p.mount.position_m + m.R_mount * boom_com(m, data);
    const Vec3<double> weight = m.total_mass_kg * g_truck;
    EXPECT_LE((cg.force_N - weight).norm(), 1e-9 * weight.norm()) << "state " << s;
    EXPECT_LE((cg.moment_Nm - com_truck.cross(weight)).norm(), 1e-9 * weight.norm()) << "state " << s;
  }
}

}  // namespace
}  // namespace boomrt::test
