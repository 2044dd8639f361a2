// boomrt's RNE and CRBA against Orocos KDL on thousands of random states.
#include <gtest/gtest.h>

#include <array>
#include <random>

#include "boom_fixtures.hpp"
#include "kdl_reference.hpp"

namespace boomrt::test {
namespace {

constexpr int kStates = 1000;
constexpr double kTol = 1e-9;

template <int N>
KDL::JntArray to_kdl(const VecN<double, N>& v, int offset = 0, int size = N) {
  KDL::JntArray a(static_cast<unsigned>(size));
  for (int i = 0; i < N; ++i) a(static_cast<unsigned>(offset + i)) = v[i];
  return a;
}

// Worst relative error of boomrt's rnea against KDL over kStates random states,
// fixed base, gravity g (frame 0).
template <int N>
double worst_rnea_error(const ModelParams<double, N>& p, const Vec3<double>& g, std::uint64_t seed) {
  const Model<double, N> m = make(p);
  Data<double, N> data;
  KDL::Chain chain = kdl_chain(p);
  EXPECT_EQ(chain.getNrOfJoints(), static_cast<unsigned>(N));
  KDL::ChainIdSolver_RNE solver(chain, KDL::Vector(g.x(), g.y(), g.z()));
  KDL::Wrenches ext(chain.getNrOfSegments(), KDL::Wrench::Zero());
  KDL::JntArray tau_kdl(N);
  BaseMotion<double> base;
  base.gravity_mps2 = g;
  std::mt19937_64 rng(seed);
  double worst = 0;
  for (int s = 0; s < kStates; ++s) {
    VecN<double, N> q, qd, qdd;
    random_state(rng, m, q, qd, qdd);
    EXPECT_GE(solver.CartToJnt(to_kdl<N>(q), to_kdl<N>(qd), to_kdl<N>(qdd), ext, tau_kdl), 0);
    const VecN<double, N> tau = rnea(m, data, q, qd, qdd, base);
    worst = std::max(worst, rel_err_inf(tau, tau_kdl.data));
  }
  return worst;
}

TEST(KdlCrossCheck, DefaultBoomJointForcesMatchKdlOn1000States) {
  const double err = worst_rnea_error(default_boom_params(), Vec3<double>(0, 0, -9.80665), 1);
  RecordProperty("worst_relative_error", std::to_string(err));
  EXPECT_LE(err, kTol);
}

TEST(KdlCrossCheck, PaperFourJointBoomMatchesKdl) {
  EXPECT_LE(worst_rnea_error(paper_boom_params(), Vec3<double>(0, 0, -9.80665), 2), kTol);
}

TEST(KdlCrossCheck, ChainsWithProductsOfInertiaAndObliquePrismaticMatchKdl) {
  std::mt19937_64 rng(3);
  for (int chain = 0; chain < 5; ++chain) {
    const ModelParams<double, 5> p = random_params<5>(rng, chain % 5);
    EXPECT_LE(worst_rnea_error(p, Vec3<double>(0, 0, -9.80665), 10 + static_cast<unsigned>(chain)), kTol)
        << "random chain " << chain;
  }
}

TEST(KdlCrossCheck, GravityAlongASlopeMatchesKdl) {
  // A truck rolled 6 degrees and pitched -4 degrees, boom mounted at yaw 0.7 rad.
  const Vec3<double> g = gravity_in_frame0(9.80665, 0.1047, -0.0698, 0.7);
  EXPECT_NEAR(g.norm(), 9.80665, 1e-12);
  EXPECT_LE(worst_rnea_error(default_boom_params(), g, 4), kTol);
}

// Worst relative errors of boomrt's joint forces and mount wrench against KDL on a
// chain with six massless virtual base joints (x, y, z slides, then x, y, z turns) at
// zero: their rates impose the base motion, and their joint forces are the wrench
// that frame 0 exerts on the boom, at frame 0's origin in frame 0 axes (the opposite
// of the mount wrench). A base at rest when `moving` is false.
struct BaseErrors {
  double tau = 0;
  double mount = 0;
};
BaseErrors worst_errors_with_virtual_base(const ModelParams<double, 5>& p, const Vec3<double>& g, bool moving,
                                          std::uint64_t seed) {
  const Model<double, 5> m = make(p);
  Data<double, 5> data;
  KDL::Chain chain = kdl_chain(p, true);
  EXPECT_EQ(chain.getNrOfJoints(), 11u);
  KDL::ChainIdSolver_RNE solver(chain, KDL::Vector(g.x(), g.y(), g.z()));
  KDL::Wrenches ext(chain.getNrOfSegments(), KDL::Wrench::Zero());
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  BaseErrors worst;
  for (int s = 0; s < kStates; ++s) {
    VecN<double, 5> q, qd, qdd;
    random_state(rng, m, q, qd, qdd);
    BaseMotion<double> base;
    base.gravity_mps2 = g;
    if (moving) {
      base.omega_radps = Vec3<double>(u(rng), u(rng), u(rng)) * 0.3;
      base.omega_dot_radps2 = Vec3<double>(u(rng), u(rng), u(rng));
      base.accel_mps2 = Vec3<double>(u(rng), u(rng), u(rng)) * 3.0;
    }
    // Virtual joints at zero: slides carry the linear acceleration; the turns carry
    // omega, and their accelerations are corrected for the cross terms between them.
    KDL::JntArray kq(11), kqd(11), kqdd(11), ktau(11);
    const Vec3<double>& w = base.omega_radps;
    const Vec3<double> cross_terms(w.y() * w.z(), -w.x() * w.z(), w.x() * w.y());
    const Vec3<double> wd = base.omega_dot_radps2 - cross_terms;
    for (unsigned k = 0; k < 3; ++k) {
      kqdd(k) = base.accel_mps2[k];
      kqd(3 + k) = w[k];
      kqdd(3 + k) = wd[k];
    }
    for (unsigned i = 0; i < 5; ++i) {
      kq(6 + i) = q[i];
      kqd(6 + i) = qd[i];
      kqdd(6 + i) = qdd[i];
    }
    EXPECT_GE(solver.CartToJnt(kq, kqd, kqdd, ext, ktau), 0);
    const VecN<double, 5> tau = rnea(m, data, q, qd, qdd, base);
    const Eigen::Matrix<double, 5, 1> ref = ktau.data.tail<5>();
    worst.tau = std::max(worst.tau, rel_err_inf(tau, ref));
    const Wrench<double> mw = mount_wrench(data);
    Eigen::Matrix<double, 6, 1> got, want;
    got << mw.force_N, mw.moment_Nm;
    want = -ktau.data.head<6>();
    worst.mount = std::max(worst.mount, rel_err_inf(got, want));
  }
  return worst;
}

TEST(KdlCrossCheck, MovingBaseMatchesKdlWithVirtualBaseJoints) {
  const BaseErrors err = worst_errors_with_virtual_base(default_boom_params(), Vec3<double>(0.3, -0.2, -9.7), true, 5);
  EXPECT_LE(err.tau, kTol);
  EXPECT_LE(err.mount, kTol);
}

// Chains that mix every joint shape the RNE specialises on (twists of 0, +-pi/2 and
// others, prismatic joints with and without a rotation, sliding along x or an oblique
// axis, origins on and off the parent's x axis, bodies on and off their x axis), on
// a fixed and on a moving base, first joint revolute and prismatic: joint forces and
// the mount wrench against KDL.
TEST(KdlCrossCheck, ChainsMixingEveryJointShapeMatchKdl) {
  std::mt19937_64 rng(31);
  std::array<int, 5> rotation_kinds{};
  int axial_offsets = 0, axial_bodies = 0, along_x = 0, joints = 0;
  for (int chain = 0; chain < 12; ++chain) {
    const ModelParams<double, 5> p = shaped_params<5>(rng, chain % 3 == 0 ? 0 : 1 + chain % 4);
    const Model<double, 5> m = make(p);
    for (std::size_t i = 0; i < 5; ++i) {
      ++rotation_kinds[static_cast<std::size_t>(m.rotation_kind[i])];
      axial_offsets += m.axial_offset[i];
      axial_bodies += m.axial_body[i];
      along_x += m.axis_along_x[i];
      ++joints;
    }
    const Vec3<double> g(0.4, -0.3, -9.7);
    for (bool moving : {false, true}) {
      const BaseErrors err = worst_errors_with_virtual_base(p, g, moving, 40 + static_cast<unsigned>(chain));
      EXPECT_LE(err.tau, kTol) << "chain " << chain << (moving ? " moving base" : " fixed base");
      EXPECT_LE(err.mount, kTol) << "chain " << chain << (moving ? " moving base" : " fixed base");
    }
  }
  // The chains did reach every specialisation, and the general cases.
  for (int count : rotation_kinds) EXPECT_GT(count, 0);
  EXPECT_GT(axial_offsets, 0);
  EXPECT_LT(axial_offsets, joints);
  EXPECT_GT(axial_bodies, 0);
  EXPECT_LT(axial_bodies, joints);
  EXPECT_GT(along_x, 0);
}

TEST(KdlCrossCheck, MassMatrixCoriolisAndGravityMatchKdlDynParam) {
  std::mt19937_64 rng(6);
  for (int chain = 0; chain < 3; ++chain) {
    const ModelParams<double, 5> p = chain == 0 ? default_boom_params() : random_params<5>(rng, chain);
    const Model<double, 5> m = make(p);
    Data<double, 5> data;
    KDL::Chain kchain = kdl_chain(p);
    KDL::ChainDynParam dyn(kchain, KDL::Vector(0, 0, -p.gravity_mps2));
    KDL::JntSpaceInertiaMatrix M(5);
    KDL::JntArray cor(5), grav(5);
    double worst_m = 0, worst_c = 0, worst_g = 0;
    for (int s = 0; s < kStates; ++s) {
      VecN<double, 5> q, qd, qdd;
      random_state(rng, m, q, qd, qdd);
      ASSERT_GE(dyn.JntToMass(to_kdl<5>(q), M), 0);
      ASSERT_GE(dyn.JntToCoriolis(to_kdl<5>(q), to_kdl<5>(qd), cor), 0);
      ASSERT_GE(dyn.JntToGravity(to_kdl<5>(q), grav), 0);
      worst_m = std::max(worst_m, rel_err_inf(mass_matrix(m, data, q), M.data));
      worst_c = std::max(worst_c, rel_err_inf(coriolis_torques(m, data, q, qd), cor.data));
      worst_g = std::max(worst_g, rel_err_inf(gravity_torques(m, data, q), grav.data));
      // The Coriolis matrix times qd is the same Coriolis vector.
      const VecN<double, 5> cqd = coriolis_matrix(m, data, q, qd) * qd;
      worst_c = std::max(worst_c, rel_err_inf(cqd, cor.data));
    }
    EXPECT_LE(worst_m, kTol) << "chain " << chain;
    EXPECT_LE(worst_c, kTol) << "chain " << chain;
    EXPECT_LE(worst_g, kTol) << "chain " << chain;
  }
}

}  // namespace
}  // namespace boomrt::test
