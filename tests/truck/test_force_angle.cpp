// The force-angle measure under dynamic wrenches, against Papadopoulos and Rey
// (ICRA 1996) written from its definition here: closed forms, the real boom's
// inertial wrenches, the sign agreement of the three measures, and the compliant
// truck under a wrench pulse (the truck's own inertia in the net wrench).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>

#include "boom_on_truck.hpp"
#include "boomrt/truck/truck.hpp"
#include "truck_test_util.hpp"

namespace bt = boomrt::truck;
using boomrt::Vec3;
using boomrt::Wrench;
using boomrt::test::kG;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Contact points from the parameters (not from TruckModel), corner order fl fr rl rr.
std::array<Vec3<double>, 4> contacts(const bt::TruckParams<double>& p) {
  const double a = p.cg_to_front_axle_m, b = p.cg_to_rear_axle_m, h = p.cg_height_m;
  return {Vec3<double>(a, 0.5 * p.front.track_m, -h), Vec3<double>(a, -0.5 * p.front.track_m, -h),
          Vec3<double>(-b, 0.5 * p.rear.track_m, -h), Vec3<double>(-b, -0.5 * p.rear.track_m, -h)};
}

// Tipping axes counter-clockwise seen from above, in the order front, left, rear,
// right: fr->fl, fl->rl, rl->rr, rr->fr.
constexpr int kAxisStart[4] = {1, 0, 2, 3};
constexpr int kAxisEnd[4] = {0, 2, 3, 1};

struct Reference {
  std::array<double, 4> theta_rad{};
  std::array<double, 4> restoring_moment_Nm{};  // about each axis, from f_r and n_r directly
  double beta_Nrad = 0;
  int edge = -1;
};

// Papadopoulos and Rey: for tipping axis a_i (unit, from contact i to i+1)
//   l_i  = (1 - a a^T)(p_{i+1} - p_ref)      axis normal from the reference point
//   f_i  = (1 - a a^T) f_r,  n_i = (a a^T) n_r
//   f*_i = f_i + (l^_i x n_i) / |l_i|         the moment as an equivalent couple force
//   theta_i = sigma_i * angle(f*_i, l_i),  sigma_i = +1 when f* points inside
//   beta = min_i theta_i * |f_r|
// f_r, n_r: net non-support force and moment about p_ref (inertial forces included).
// Axes counter-clockwise: f* points inside when a . (l x f*) > 0.
Reference papadopoulos_rey(const std::array<Vec3<double>, 4>& c, const Vec3<double>& p_ref,
                           const Vec3<double>& f_r, const Vec3<double>& n_r) {
  Reference r;
  double best = 1e300;
  for (int i = 0; i < 4; ++i) {
    const Vec3<double> p1 = c[kAxisStart[i]], p2 = c[kAxisEnd[i]];
    const Vec3<double> a = (p2 - p1).normalized();
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - a * a.transpose();
    const Vec3<double> l = P * (p2 - p_ref);
    const Vec3<double> f_i = P * f_r;
    const Vec3<double> n_i = a * a.dot(n_r);
    const Vec3<double> f_star = f_i + l.normalized().cross(n_i) / l.norm();
    const double sigma = a.dot(l.cross(f_star)) > 0 ? 1.0 : -1.0;
    r.theta_rad[i] = sigma * std::atan2(l.cross(f_star).norm(), l.dot(f_star));
    // The moment of the net wrench about the axis, taken without f*: positive when
    // it turns the vehicle onto the polygon (minus the right-handed moment about a).
    r.restoring_moment_Nm[i] = -a.dot(n_r + (p_ref - p1).cross(f_r));
    if (r.theta_rad[i] < best) {
      best = r.theta_rad[i];
      r.edge = i;
    }
  }
  r.beta_Nrad = best * f_r.norm();
  return r;
}

std::array<double, 4> unsprung_masses(const bt::TruckParams<double>& p) {
  return {p.front.unsprung_mass_kg, p.front.unsprung_mass_kg, p.rear.unsprung_mass_kg, p.rear.unsprung_mass_kg};
}

double vehicle_mass(const bt::TruckParams<double>& p) {
  return p.sprung_mass_kg + 2 * p.front.unsprung_mass_kg + 2 * p.rear.unsprung_mass_kg;
}

// The applied net wrench about the sprung CG, from the parameters: the boom's CG
// wrench, the sprung weight at the CG and the unsprung weights at the contacts.
void applied_net_wrench(const bt::TruckParams<double>& p, const Wrench<double>& w, const Vec3<double>& g,
                        Vec3<double>& f_r, Vec3<double>& n_r) {
  const auto c = contacts(p);
  const auto mu = unsprung_masses(p);
  f_r = w.force_N + vehicle_mass(p) * g;
  n_r = w.moment_Nm;
  for (std::size_t i = 0; i < 4; ++i) n_r += c[i].cross(mu[i] * g);
}

// The real boom's wrench on the truck while it moves (RNE with velocities and
// accelerations, base fixed), gravity g in truck axes.
Wrench<double> moving_boom_wrench(boomrt::test::Boom& boom, const boomrt::test::Q5& q,
                                  const boomrt::test::Q5& qd, const boomrt::test::Q5& qdd,
                                  const Vec3<double>& g_truck) {
  boomrt::BaseMotion<double> base;
  base.gravity_mps2 = boom.model.R_mount.transpose() * g_truck;
  boomrt::rnea(boom.model, boom.data, q, qd, qdd, base);
  return boomrt::cg_wrench(boom.model, boomrt::mount_wrench(boom.data));
}

boomrt::test::Q5 random_pose(const boomrt::test::Boom& boom, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  boomrt::test::Q5 q;
  for (int j = 0; j < 5; ++j) {
    q[j] = boom.model.q_min[static_cast<std::size_t>(j)] +
           u(rng) * (boom.model.q_max[static_cast<std::size_t>(j)] - boom.model.q_min[static_cast<std::size_t>(j)]);
  }
  return q;
}

}  // namespace

// Closed forms. Unloaded truck on level ground: the side edges' angle is atan(t/2h).
// Accelerating sideways by a = (m_v / m_s) g t / (2h) (the unsprung masses' inertia
// acts at the ground in this model) puts the resultant through the far edge: its
// angle is 0, the centre of pressure is on it and both wheels off it carry nothing.
// Accelerating upwards by 2 g turns the net force up: every angle is -(pi - atan(d/h)).
TEST(ForceAngle, ClosedForms) {
  const auto p = bt::default_truck<double>();
  const auto m = boomrt::test::default_truck_model();
  const bt::StabilityThresholds<double> thr;
  const double h = p.cg_height_m, half_t = 0.5 * p.front.track_m;
  const int right = static_cast<int>(bt::index(bt::Edge::kRight));
  const int left = static_cast<int>(bt::index(bt::Edge::kLeft));

  const auto level = bt::assess_truck(m, Wrench<double>{}, 0.0, 0.0, thr);
  EXPECT_NEAR(level.stability.edge_angle_rad[static_cast<std::size_t>(right)], std::atan(half_t / h), 1e-12);

  // Accelerating towards +y (left): the inertial force points right, at the CG.
  const double a_tip = vehicle_mass(p) / p.sprung_mass_kg * kG * half_t / h;
  auto sideways = [&](double a) {
    bt::TruckInputs<double> in;
    in.gravity_mps2 = Vec3<double>(0.0, -a, -kG);  // gravity minus acceleration
    return bt::assess_truck(m, in, thr);
  };
  const auto at = sideways(a_tip);
  EXPECT_NEAR(at.stability.edge_angle_rad[static_cast<std::size_t>(right)], 0.0, 1e-12);
  EXPECT_NEAR(at.stability.cop_margin_m, 0.0, 1e-12);
  EXPECT_EQ(at.stability.cop_edge, bt::Edge::kRight);
  EXPECT_EQ(at.stability.critical_edge, bt::Edge::kRight);
  ASSERT_EQ(at.status, bt::QuasiStaticStatus::kOk);
  EXPECT_NEAR(at.loads.load_N[0] + at.loads.load_N[2], 0.0, 1e-6);  // fl + rl
  const auto below = sideways(a_tip * (1 - 1e-6));
  const auto above = sideways(a_tip * (1 + 1e-6));
  EXPECT_GT(below.stability.force_angle_Nrad, 0.0);
  EXPECT_EQ(below.status, bt::QuasiStaticStatus::kOk);
  EXPECT_LT(above.stability.force_angle_Nrad, 0.0);
  EXPECT_EQ(above.status, bt::QuasiStaticStatus::kTipOver);
  EXPECT_TRUE(above.stability.tip_over);

  // Net force up (upward acceleration 2 g): the truck leaves the ground.
  bt::TruckInputs<double> up;
  up.gravity_mps2 = Vec3<double>(0.0, 0.0, kG);
  const auto lifted = bt::assess_truck(m, up, thr);
  EXPECT_NEAR(lifted.stability.edge_angle_rad[static_cast<std::size_t>(left)], -(kPi - std::atan(half_t / h)),
              1e-12);
  EXPECT_NEAR(lifted.stability.force_angle_rad, -(kPi - std::atan(half_t / h)), 1e-12);
  EXPECT_TRUE(lifted.stability.tip_over);
  EXPECT_TRUE(lifted.stability.applied_tip_over);
}

// The implementation's per-edge angles, beta and critical edge equal the reference's
// over the real boom's inertial wrenches (random poses, joint rates up to 1 rad/s
// and accelerations up to 20 rad/s^2 or m/s^2, slopes up to 0.2 rad) and synthetic
// wrenches with large horizontal forces, net upward forces and yaw moments. With
// the reference point moved (to the truck's own centre of mass) the angles change
// but their signs may not: the moment about an axis does not depend on it.
TEST(ForceAngle, MatchesPapadopoulosReyOverDynamicWrenches) {
  const auto p = bt::default_truck<double>();
  const auto m = boomrt::test::default_truck_model();
  const auto c = contacts(p);
  const bt::StabilityThresholds<double> thr;
  boomrt::test::Boom boom(boomrt::test::kRatedKg);
  std::mt19937 rng(1996u);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double W = vehicle_mass(p) * kG;
  // The truck's own centre of mass (sprung at the CG, unsprung at the contacts).
  Vec3<double> com = Vec3<double>::Zero();
  const auto mu = unsprung_masses(p);
  for (std::size_t i = 0; i < 4; ++i) com += mu[i] * c[i];
  com /= vehicle_mass(p);
  int negative = 0, upward = 0;
  for (int k = 0; k < 3000; ++k) {
    const Vec3<double> g = bt::gravity_in_truck(kG, 0.2 * u(rng), 0.2 * u(rng));
    Wrench<double> w;
    if (k % 2 == 0) {
      boomrt::test::Q5 qd, qdd;
      for (int j = 0; j < 5; ++j) {
        qd[j] = u(rng);
        qdd[j] = 20.0 * u(rng);
      }
      w = moving_boom_wrench(boom, random_pose(boom, rng), qd, qdd, g);
    } else {
      w.force_N = Vec3<double>(W * u(rng), W * u(rng), W * (-0.25 + 1.75 * u(rng)));  // up to 0.5 W net up
      w.moment_Nm = Vec3<double>(150e3 * u(rng), 150e3 * u(rng), 50e3 * u(rng));
    }
    Vec3<double> f_r, n_r;
    applied_net_wrench(p, w, g, f_r, n_r);
    if (f_r.z() > 0) ++upward;
    const Reference ref = papadopoulos_rey(c, Vec3<double>::Zero(), f_r, n_r);
    bt::TruckInputs<double> in;
    in.cg_wrench = w;
    in.gravity_mps2 = g;
    const auto a = bt::assess_truck(m, in, thr);
    ASSERT_NE(a.status, bt::QuasiStaticStatus::kRejectedInput);
    for (std::size_t e = 0; e < 4; ++e) {
      EXPECT_NEAR(a.stability.edge_angle_rad[e], ref.theta_rad[e], 1e-10) << "case " << k << " edge " << e;
    }
    EXPECT_EQ(static_cast<int>(bt::index(a.stability.critical_edge)), ref.edge) << "case " << k;
    EXPECT_NEAR(a.stability.force_angle_Nrad, ref.beta_Nrad, 1e-9 * (1 + std::fabs(ref.beta_Nrad)));
    // The per-tick applied measure is the same computation through the pseudo-angle.
    bt::WheelLoads<double> loads;
    loads.load_N = m.static_load_N;
    const auto st = bt::evaluate_stability(m, loads, w, g, thr);
    EXPECT_NEAR(st.applied_force_angle_Nrad, ref.beta_Nrad, 1e-9 * (1 + std::fabs(ref.beta_Nrad)));
    EXPECT_EQ(st.applied_tip_over, ref.beta_Nrad < 0 || f_r.z() >= 0) << "case " << k;
    // Moved reference point: same signs, and the moment about every axis equals
    // the one taken about the CG.
    const Vec3<double> n_com = n_r - com.cross(f_r);  // n about com = n_cg + (cg - com) x f
    const Reference moved = papadopoulos_rey(c, com, f_r, n_com);
    for (std::size_t e = 0; e < 4; ++e) {
      EXPECT_EQ(moved.theta_rad[e] > 0, ref.theta_rad[e] > 0) << "case " << k << " edge " << e;
      EXPECT_NEAR(moved.restoring_moment_Nm[e], ref.restoring_moment_Nm[e], 1e-9 * W);
      EXPECT_EQ(ref.theta_rad[e] > 0, ref.restoring_moment_Nm[e] > 0);
    }
    if (ref.beta_Nrad < 0) ++negative;
  }
  // The sweep covers both signs and net upward forces.
  EXPECT_GT(negative, 300);
  EXPECT_GT(upward, 100);
}

// Rigid-body quasi-static case: along the real boom's inertial wrench, scaled, the
// force angle, the centre-of-pressure margin and the quasi-static solve change sign
// at the same scale, and there the two wheels off the critical edge carry nothing.
TEST(ForceAngle, SignAgreesWithCopMarginAndLiftOffQuasiStatic) {
  const auto p = bt::default_truck<double>();
  const auto m = boomrt::test::default_truck_model();
  const bt::StabilityThresholds<double> thr;
  boomrt::test::Boom boom(boomrt::test::kRatedKg);
  std::mt19937 rng(42u);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double W = vehicle_mass(p) * kG;
  int crossings = 0, checked = 0;
  for (int k = 0; k < 300; ++k) {
    const Vec3<double> g = bt::gravity_in_truck(kG, 0.1 * u(rng), 0.1 * u(rng));
    const auto q = random_pose(boom, rng);
    boomrt::test::Q5 qd, qdd;
    for (int j = 0; j < 5; ++j) {
      qd[j] = 0.5 * u(rng);
      qdd[j] = u(rng);
    }
    auto at = [&](double scale) {
      bt::TruckInputs<double> in;
      in.cg_wrench = moving_boom_wrench(boom, q, qd, scale * qdd, g);
      in.gravity_mps2 = g;
      return bt::assess_truck(m, in, thr);
    };
    // Signs agree at every scale.
    for (double scale : {0.0, 5.0, 20.0, 60.0, 200.0}) {
      const auto a = at(scale);
      ++checked;
      const bool stands = a.status == bt::QuasiStaticStatus::kOk;
      EXPECT_EQ(a.stability.force_angle_Nrad > 0, a.stability.cop_margin_m > 0) << k << " x" << scale;
      EXPECT_EQ(a.stability.force_angle_Nrad > 0, stands) << k << " x" << scale;
    }
    if (!(at(0.0).stability.cop_margin_m > 0) || at(200.0).stability.cop_margin_m > 0) continue;
    double lo = 0.0, hi = 200.0;
    for (int it = 0; it < 200 && hi - lo > 1e-10 * hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      (at(mid).stability.cop_margin_m > 0 ? lo : hi) = mid;
    }
    const auto inside = at(lo * (1 - 1e-7));
    const auto outside = at(hi * (1 + 1e-7));
    ++crossings;
    EXPECT_GT(inside.stability.force_angle_Nrad, 0.0);
    EXPECT_LT(outside.stability.force_angle_Nrad, 0.0);
    // The edge the CoP leaves by. Its force angle is not compared: at the lift-off point
    // both its support moment and the resultant's normal component are 0, an angle of
    // 0/0 that rounding (aarch64's and armhf's fused multiply-adds) reads as 0 or as half
    // a turn; near a corner of the wheel polygon another edge is then the critical one.
    const std::size_t e = bt::index(inside.stability.cop_edge);
    ASSERT_EQ(inside.status, bt::QuasiStaticStatus::kOk);
    EXPECT_EQ(outside.status, bt::QuasiStaticStatus::kTipOver);
    // The pair off that edge has let go.
    double off_edge_N = 0;
    for (std::size_t i = 0; i < 4; ++i) {
      if (m.corner_lever_m[e][i] > 0) off_edge_N += inside.loads.load_N[i];
    }
    EXPECT_LT(off_edge_N, 1e-5 * W) << k;
  }
  EXPECT_GT(checked, 1000);
  EXPECT_GT(crossings, 50);
}

namespace {

// The net non-support wrench of the moving truck with every inertial (d'Alembert)
// force, from the ride model's accelerations: sprung heave at the CG, roll and
// pitch about it, each wheel's vertical acceleration at its contact point.
void inertial_net_wrench(const bt::TruckParams<double>& p, const bt::TruckModel<double>& m,
                         const bt::TruckState<double>& s, const bt::TruckInputs<double>& in, Vec3<double>& f_r,
                         Vec3<double>& n_r) {
  applied_net_wrench(p, in.cg_wrench, in.gravity_mps2, f_r, n_r);
  Vec3<double> body_acc;
  bt::Corners<double> wheel_acc;
  bt::WheelLoads<double> loads;
  bt::accelerations(m, s, in, bt::body_generalised_forces(m, in.cg_wrench, in.gravity_mps2), body_acc, wheel_acc,
                    loads);
  const auto c = contacts(p);
  f_r.z() -= p.sprung_mass_kg * body_acc(0);
  n_r.x() -= p.roll_inertia_kgm2 * body_acc(1);
  n_r.y() -= p.pitch_inertia_kgm2 * body_acc(2);
  for (std::size_t i = 0; i < 4; ++i) {
    const Vec3<double> inertial(0.0, 0.0, -m.unsprung_mass_kg[i] * wheel_acc[i]);
    f_r += inertial;
    n_r += c[i].cross(inertial);
  }
}

struct PulseRun {
  int ticks = 0, applied_tip_over_ticks = 0, tip_over_ticks = 0, lifted_pair_ticks = 0, lift_offs = 0;
  int airborne_ticks = 0;  // no wheel carried anything
  double min_cop_margin_m = 1e9, min_load_ratio = 1e9, min_force_angle_Nrad = 1e9;
  double min_applied_force_angle_Nrad = 1e9;
};

// The default truck at rest under `held`, then `pulse` for pulse_ticks ticks of
// 1 ms, then `held` again; every tick checks the per-tick measures against the
// reference fed with the inertial net wrench, and the sign agreement.
PulseRun run_pulse(const Wrench<double>& held, const Wrench<double>& pulse, int pulse_ticks, int total_ticks) {
  const auto p = bt::default_truck<double>();
  const auto m = boomrt::test::default_truck_model();
  const auto c = contacts(p);
  const bt::StabilityThresholds<double> thr;
  bt::TruckInputs<double> in;
  in.cg_wrench = held;
  bt::QuasiStatic<double> qs;
  EXPECT_EQ(bt::quasi_static(m, in, qs), bt::QuasiStaticStatus::kOk);
  bt::TruckData<double> d;
  d.state = qs.state;
  d.loads = qs.loads;
  PulseRun r;
  for (int t = 0; t < total_ticks; ++t) {
    in.cg_wrench = (t >= 100 && t < 100 + pulse_ticks) ? pulse : held;
    const bt::StepStatus step = bt::truck_step(m, d, in, 1e-3);
    if (step == bt::StepStatus::kOutOfRange) break;
    EXPECT_EQ(step, bt::StepStatus::kOk);
    const auto st = bt::evaluate_stability(m, d.loads, in.cg_wrench, in.gravity_mps2, thr);
    ++r.ticks;
    // Airborne (no wheel carries anything: an upward pulse, reached on one target's
    // rounding and not another's): no support, no force angle -- the library says so.
    double support_N = 0;
    for (double n : d.loads.load_N) support_N += n;
    if (!(support_N > 0)) {
      EXPECT_TRUE(st.tip_over) << "tick " << t;
      EXPECT_EQ(st.force_angle_Nrad, 0.0) << "tick " << t;
      ++r.tip_over_ticks;
      ++r.lifted_pair_ticks;
      ++r.airborne_ticks;
      continue;
    }
    // Inertia included: the reference from the accelerations gives the same angle.
    Vec3<double> f_r, n_r;
    inertial_net_wrench(p, m, d.state, in, f_r, n_r);
    const Reference ref = papadopoulos_rey(c, Vec3<double>::Zero(), f_r, n_r);
    EXPECT_NEAR(st.force_angle_rad, ref.theta_rad[static_cast<std::size_t>(ref.edge)], 1e-9) << "tick " << t;
    EXPECT_NEAR(st.force_angle_Nrad, ref.beta_Nrad, 1e-9 * std::fabs(ref.beta_Nrad) + 1e-6) << "tick " << t;
    // The three measures agree on the moving truck: tip_over exactly when both
    // wheels off an edge carry nothing; otherwise the CoP is strictly inside.
    bool pair_lifted = false;
    for (std::size_t e = 0; e < 4; ++e) {
      double off_edge_N = 0;
      for (std::size_t i = 0; i < 4; ++i) off_edge_N += m.corner_lever_m[e][i] > 0 ? d.loads.load_N[i] : 0.0;
      pair_lifted = pair_lifted || off_edge_N == 0.0;
    }
    EXPECT_EQ(st.tip_over, pair_lifted) << "tick " << t;
    EXPECT_EQ(st.force_angle_Nrad > 0, !pair_lifted) << "tick " << t;
    if (pair_lifted) {
      EXPECT_NEAR(st.cop_margin_m, 0.0, 1e-9) << "tick " << t;
    } else {
      EXPECT_GT(st.cop_margin_m, 0.0) << "tick " << t;
    }
    // The applied measure is the wrench's: the same as at rest under it.
    const auto rest = bt::assess_truck(m, in, thr);
    EXPECT_NEAR(st.applied_force_angle_Nrad, rest.stability.force_angle_Nrad, 1e-6);
    EXPECT_EQ(st.applied_tip_over, rest.stability.tip_over);
    EXPECT_TRUE(st.tip_over_imminent || !st.applied_tip_over);
    r.applied_tip_over_ticks += st.applied_tip_over ? 1 : 0;
    r.tip_over_ticks += st.tip_over ? 1 : 0;
    r.lifted_pair_ticks += pair_lifted ? 1 : 0;
    r.min_cop_margin_m = std::min(r.min_cop_margin_m, st.cop_margin_m);
    r.min_load_ratio = std::min(r.min_load_ratio, st.min_load_ratio);
    r.min_force_angle_Nrad = std::min(r.min_force_angle_Nrad, st.force_angle_Nrad);
    r.min_applied_force_angle_Nrad = std::min(r.min_applied_force_angle_Nrad, st.applied_force_angle_Nrad);
  }
  r.lift_offs = static_cast<int>(d.counters.lift_offs);
  return r;
}

}  // namespace

// What the closed-loop sim met: the rated boom over the left side (slew-to-side's
// end pose), and for 12 ms a hard acceleration whose wrench the truck could not hold
// statically. The applied (rigid-truck) force angle is negative for exactly those
// 12 ticks; the compliant truck's body takes the impulse with its roll inertia,
// the loads hardly move, no wheel lifts, and the force angle with the truck's
// inertia stays positive: no tip-over. The same wrench held does tip the truck:
// both right wheels lift and tip_over follows the pivoting exactly.
TEST(ForceAngle, WrenchPulseIsTakenByTheTrucksInertia) {
  const auto m = boomrt::test::default_truck_model();
  const bt::StabilityThresholds<double> thr;
  boomrt::test::Boom boom(boomrt::test::kRatedKg);
  const auto q = boomrt::test::pose(90.0, 17.19, 0.0, 1.2, 0.0);
  const boomrt::test::Q5 zero = boomrt::test::Q5::Zero();
  boomrt::test::Q5 qdd = zero;
  qdd[1] = 2.0;  // the lower boom's hard acceleration upwards [rad/s^2]
  const Wrench<double> held = moving_boom_wrench(boom, q, zero, zero, boomrt::test::kLevel);
  const Wrench<double> pulse = moving_boom_wrench(boom, q, zero, qdd, boomrt::test::kLevel);
  bt::TruckInputs<double> in;
  in.cg_wrench = held;
  const auto at_rest = bt::assess_truck(m, in, thr);
  in.cg_wrench = pulse;
  const auto pulse_at_rest = bt::assess_truck(m, in, thr);
  ASSERT_FALSE(at_rest.stability.tip_over);
  ASSERT_EQ(pulse_at_rest.status, bt::QuasiStaticStatus::kTipOver);  // beyond what the truck holds

  const PulseRun r = run_pulse(held, pulse, 12, 1500);
  std::printf("12 ms pulse: applied force angle min %.0f N rad (negative %d ticks); with the truck's inertia "
              "min %.0f N rad, min CoP margin %.3f m (%.3f at rest), min load ratio %.3f, tip_over %d ticks, "
              "lift-offs %d\n",
              r.min_applied_force_angle_Nrad, r.applied_tip_over_ticks, r.min_force_angle_Nrad,
              r.min_cop_margin_m, at_rest.stability.cop_margin_m, r.min_load_ratio, r.tip_over_ticks, r.lift_offs);
  EXPECT_EQ(r.ticks, 1500);
  EXPECT_EQ(r.applied_tip_over_ticks, 12);
  EXPECT_LT(r.min_applied_force_angle_Nrad, 0.0);
  EXPECT_EQ(r.tip_over_ticks, 0);
  EXPECT_EQ(r.lift_offs, 0);
  // The body's roll after the impulse moves the loads by less than half the margin.
  EXPECT_GT(r.min_force_angle_Nrad, 0.5 * at_rest.stability.force_angle_Nrad);
  EXPECT_GT(r.min_cop_margin_m, 0.5 * at_rest.stability.cop_margin_m);

  // Held: the truck rolls onto its left wheels and pivots (then leaves the model).
  const PulseRun held_on = run_pulse(held, pulse, 100000, 1500);
  std::printf("held: tip_over %d of %d ticks, both wheels off an edge lifted %d ticks, lift-offs %d\n",
              held_on.tip_over_ticks, held_on.ticks, held_on.lifted_pair_ticks, held_on.lift_offs);
  EXPECT_GT(held_on.tip_over_ticks, 0);
  EXPECT_EQ(held_on.tip_over_ticks, held_on.lifted_pair_ticks);
  EXPECT_GE(held_on.lift_offs, 2);
}

// Random pulses (size, direction, length) on the compliant truck: at every tick the
// per-tick force angle is the reference's with the inertial net wrench, and its sign
// agrees with the loads' centre of pressure and with wheel lift (run_pulse checks).
TEST(ForceAngle, InertialForceAngleAgreesWithLoadsOverRandomPulses) {
  const auto p = bt::default_truck<double>();
  std::mt19937 rng(2026u);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double W = vehicle_mass(p) * kG;
  int tipped_runs = 0, pulse_only_runs = 0;
  for (int k = 0; k < 40; ++k) {
    Wrench<double> held, pulse;
    held.force_N = Vec3<double>(0.0, 0.0, -10e3);
    held.moment_Nm = Vec3<double>(20e3 * u(rng), 20e3 * u(rng), 0.0);
    pulse.force_N = held.force_N + Vec3<double>(0.2 * W * u(rng), 0.2 * W * u(rng), 0.3 * W * u(rng));
    const double psi = kPi * u(rng);
    pulse.moment_Nm = held.moment_Nm + (60e3 + 60e3 * u(rng)) * Vec3<double>(std::cos(psi), std::sin(psi), 0.1);
    const int len = 5 + static_cast<int>(100.0 * (1 + u(rng)));
    const PulseRun r = run_pulse(held, pulse, len, 800);
    if (r.tip_over_ticks > 0) ++tipped_runs;
    if (r.applied_tip_over_ticks > 0 && r.tip_over_ticks == 0) ++pulse_only_runs;
  }
  // Both outcomes occur: pulses the truck rides out, and pulses that lift a pair.
  // How the 40 runs split differs between targets (x86-64 and aarch64 round the
  // ride model differently, and a wheel's lift-off amplifies it); the per-tick
  // agreement above holds on every one.
  EXPECT_GT(tipped_runs, 0);
  EXPECT_GT(pulse_only_runs, 0);
}

// The per-tick minimum orders a negative-zero moment with a force pointing away
// from the axis as atan2 does (-pi, the least stable), not as +pi.
TEST(ForceAngle, PseudoAngleOrdersNegativeZeroLikeAtan2) {
  EXPECT_LT(bt::detail::pseudo_angle(-0.0, -1.0), bt::detail::pseudo_angle(-1e-300, -1.0) + 1e-12);
  EXPECT_LT(bt::detail::pseudo_angle(-0.0, -1.0), bt::detail::pseudo_angle(0.0, 1.0));
  EXPECT_GT(bt::detail::pseudo_angle(0.0, -1.0), bt::detail::pseudo_angle(1.0, -1.0));
  EXPECT_DOUBLE_EQ(std::atan2(-0.0, -1.0), -kPi);
}
