// boomrt's RNE and CRBA against Orocos KDL on thousands of random states.
#include <gtest/gtest.h>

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
  const double err = worst_rnea_error(default_params(), Vec3<double>(0, 0, -9.80665), 1);
  RecordProperty("worst_relative_error", std::to_string(err));
  EXPECT_LE(err, kTol);
}

TEST(KdlCrossCheck, PaperFourJointBoomMatchesKdl) {
  EXPECT_LE(worst_rnea_error(paper_params(), Vec3<double>(0, 0, -9.80665), 2), kTol);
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
  EXPECT_LE(worst_rnea_error(default_params(), g, 4), kTol);
}

TEST(KdlCrossCheck, MovingBaseMatchesKdlWithVirtualBaseJoints) {
  const ModelParams<double, 5> p = default_params();
  const Model<double, 5> m = make(p);
  Data<double, 5> data;
  KDL::Chain chain = kdl_chain(p, true);
  ASSERT_EQ(chain.getNrOfJoints(), 11u);
  const Vec3<double> g(0.3, -0.2, -9.7);
  KDL::ChainIdSolver_RNE solver(chain, KDL::Vector(g.x(), g.y(), g.z()));
  KDL::Wrenches ext(chain.getNrOfSegments(), KDL::Wrench::Zero());
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  double worst = 0;
  for (int s = 0; s < kStates; ++s) {
    VecN<double, 5> q, qd, qdd;
    random_state(rng, m, q, qd, qdd);
    BaseMotion<double> base;
    base.gravity_mps2 = g;
    base.omega_radps = Vec3<double>(u(rng), u(rng), u(rng)) * 0.3;
    base.omega_dot_radps2 = Vec3<double>(u(rng), u(rng), u(rng));
    base.accel_mps2 = Vec3<double>(u(rng), u(rng), u(rng)) * 3.0;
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
    ASSERT_GE(solver.CartToJnt(kq, kqd, kqdd, ext, ktau), 0);
    const VecN<double, 5> tau = rnea(m, data, q, qd, qdd, base);
    Eigen::Matrix<double, 5, 1> ref = ktau.data.tail<5>();
    worst = std::max(worst, rel_err_inf(tau, ref));
  }
  EXPECT_LE(worst, kTol);
}

TEST(KdlCrossCheck, MassMatrixCoriolisAndGravityMatchKdlDynParam) {
  std::mt19937_64 rng(6);
  for (int chain = 0; chain < 3; ++chain) {
    const ModelParams<double, 5> p = chain == 0 ? default_params() : random_params<5>(rng, chain);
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
