// The tip move on the shipped boom and truck, driven as the ECU node drives it but
// with an ideal executive (each waypoint reached on the tick after it is issued):
// the move ends on the shape the search chose and puts the tip on the target; its
// path, checked densely here by the envelope's own margin, stays at or above the
// warning level when the move says it does, and the retract-first path is taken when
// the direct one would not; rebalance holds the tip within the tolerance at every
// densely sampled point and ends no worse than it started; refusals say why; the
// work is done in units, one a tick that has room, and a copy goes on as the original.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "boomrt/dynamics/boom.hpp"
#include "boomrt/ecu/tip_move.hpp"
#include "boomrt/machine_file/executive_config.hpp"
#include "boomrt/machine_file/machine_config.hpp"
#include "boomrt/truck/truck.hpp"
#include "shipped_machines.hpp"

namespace {
using namespace boomrt;
namespace bt = boomrt::truck;
using ecu::TipMove;
using ecu::TipMoveMode;
using ecu::TipMovePath;
using ecu::TipMoveRefusal;
using ecu::TipMoveState;
using ecu::TipMoveTick;

template <int N>
struct Rig {
  config::MachineConfig<N> cfg;
  Model<double, N> boom;
  bt::TruckModel<double> truck;
  ecu::ExecutiveConfig<double, N> exec;
  ecu::TipMoveConfig<double> tip;
};

template <int N>
Rig<N> make_rig(const config::MachineConfig<N>& cfg, double payload_kg) {
  Rig<N> r;
  r.cfg = cfg;
  r.cfg.boom.payload.mass_kg = payload_kg;
  EXPECT_TRUE(build_model(r.cfg.boom, r.boom).ok());
  EXPECT_EQ(bt::build_truck(r.cfg.truck, r.truck, nullptr), bt::BuildStatus::kOk);
  r.exec = config::executive_config_from(r.cfg, r.boom, 0.001);
  r.tip.shape.warning_margin_m = r.exec.envelope.warning_margin;
  return r;
}

Rig<5> default_rig(double payload_kg) { return make_rig(boomrt::test::default_machine(), payload_kg); }

// The envelope's margin of the boom held at q (as the executive computes it).
template <int N>
double held_margin(const Rig<N>& r, const VecN<double, N>& q, const Vec3<double>& g) {
  Data<double, N> d;
  return bt::applied_cop_margin(r.truck, bt::held_boom_cg_wrench(r.boom, d, q, g), g);
}

template <int N>
Vec3<double> tip_of(const Rig<N>& r, const VecN<double, N>& q) {
  Data<double, N> d;
  forward_kinematics(r.boom, d, q);
  return r.boom.mount_position_m + r.boom.R_mount * d.p0_tool_m;
}

// Runs a request to its end with an ideal executive; returns the joint positions the
// waypoints led to, every waypoint in `visited` (the start first).
struct Outcome {
  int ticks = 0;
  std::vector<VecN<double, 5>> visited;
};

template <int N>
Outcome run(TipMove<double, N>& move, const Rig<N>& r, const VecN<double, N>& q0, const Vec3<double>& g,
            TipMoveMode mode, const Vec3<double>& target, int max_ticks = 20000, int work_every = 1) {
  Outcome o;
  TipMoveTick<double, N> t;
  t.believed_boom = &r.boom;
  t.q_target = q0;
  t.q_estimate = q0;
  t.state = control::SystemState::kRun;
  t.gravity_slope_truck_mps2 = g;
  t.gravity_attitude_truck_mps2 = g;
  std::vector<VecN<double, 5>> visited;
  VecN<double, 5> q5 = VecN<double, 5>::Zero();
  q5.head<N>() = q0;
  visited.push_back(q5);
  move.request(mode, target, 0.0);
  for (o.ticks = 0; o.ticks < max_ticks; ++o.ticks) {
    t.may_work = o.ticks % work_every == 0;
    VecN<double, N> sp;
    double T = -1;
    if (move.step(t, sp, T)) {
      EXPECT_EQ(T, 0.0);
      t.q_target = sp;  // the ideal executive: there on the next tick
      q5.head<N>() = sp;
      visited.push_back(q5);
    }
    const TipMoveState s = move.report().state;
    if (s == TipMoveState::kArrived || s == TipMoveState::kRefused) break;
  }
  o.visited = visited;
  return o;
}

// The lowest envelope margin along the joint-space segments between the visited
// waypoints, 200 points a segment.
double dense_min_margin(const Rig<5>& r, const std::vector<VecN<double, 5>>& w, const Vec3<double>& g) {
  double m = held_margin(r, w.front(), g);
  for (std::size_t k = 1; k < w.size(); ++k) {
    for (int i = 1; i <= 200; ++i) {
      const double s = i / 200.0;
      m = std::fmin(m, held_margin(r, VecN<double, 5>(w[k - 1] + s * (w[k] - w[k - 1])), g));
    }
  }
  return m;
}

VecN<double, 5> level_pose(double slew, double lower, double upper, double ext) {
  VecN<double, 5> q;
  q << slew, lower, upper, ext, -(lower + upper);
  return q;
}

TEST(TipMove, ArrivesOnTheChosenShapeWithTheTipOnTheTarget) {
  const Rig<5> r = default_rig(159.0);
  TipMove<double, 5> move;
  ASSERT_EQ(move.configure(r.boom, r.truck, r.cfg.stability, r.tip, r.exec.reference), TipChainError::kOk);
  const Vec3<double> g = bt::gravity_in_truck(r.truck.gravity_mps2, 0.0, 0.0);
  const VecN<double, 5> q0 = level_pose(0.0, 0.5, 0.2, 0.5);
  const Vec3<double> target(-2.0, -7.0, 4.0);  // far over the right side
  const Outcome o = run(move, r, q0, g, TipMoveMode::kStable, target);
  ASSERT_EQ(move.report().state, TipMoveState::kArrived) << ecu::to_string(move.report().refusal);
  EXPECT_LE((tip_of(r, VecN<double, 5>(o.visited.back())) - target).norm(), 1e-9);
  EXPECT_EQ((o.visited.back() - move.search().chosen().q).norm(), 0.0);
  EXPECT_EQ(move.report().min_load_ratio, move.search().chosen().min_load_ratio);
  EXPECT_EQ(move.report().naive_min_load_ratio, move.search().naive().min_load_ratio);
  EXPECT_GE(move.report().min_load_ratio, move.report().naive_min_load_ratio);
  // The work: the search's candidates plus the path's checks, one unit a tick.
  EXPECT_GT(move.counters().units, 200U);
  EXPECT_EQ(move.counters().waypoints_issued, static_cast<unsigned>(o.visited.size() - 1));
}

TEST(TipMove, NearestModeArrivesOnTheNaiveShape) {
  const Rig<5> r = default_rig(159.0);
  TipMove<double, 5> move;
  ASSERT_EQ(move.configure(r.boom, r.truck, r.cfg.stability, r.tip, r.exec.reference), TipChainError::kOk);
  const Vec3<double> g = bt::gravity_in_truck(r.truck.gravity_mps2, 0.0, 0.0);
  const Outcome o = run(move, r, level_pose(0.3, 0.5, 0.2, 0.5), g, TipMoveMode::kNearest, Vec3<double>(2.0, -6.0, 5.0));
  ASSERT_EQ(move.report().state, TipMoveState::kArrived);
  EXPECT_EQ((o.visited.back() - move.search().naive().q).norm(), 0.0);
  EXPECT_EQ(move.report().min_load_ratio, move.report().naive_min_load_ratio);
}

// Over a set of starts and targets: when the move says its path keeps the warning
// level, a dense check by the envelope's margin agrees (to the sampling's resolution);
// and some case needs the retract-first path, where the direct line would dip below.
TEST(TipMove, PathKeepsTheWarningLevelWhereItSaysAndRetractsWhenTheDirectLineWouldNot) {
  const Rig<5> r = default_rig(238.5);
  const Vec3<double> g = bt::gravity_in_truck(r.truck.gravity_mps2, 5.0 * 3.14159265358979323846 / 180.0, 0.0);
  const double warning = r.tip.shape.warning_margin_m;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int met = 0, retracted = 0, arrived = 0;
  // Starts and targets from level-platform shapes inside the limits.
  auto draw = [&]() {
    for (;;) {
      VecN<double, 5> q = level_pose(r.boom.q_min[0] + u(rng) * 6.2, 1.4 * u(rng), -0.2 + 1.5 * u(rng), 1.2 * u(rng));
      if (q[4] >= r.boom.q_min[4] && q[4] <= r.boom.q_max[4] && q[0] <= r.boom.q_max[0]) return q;
    }
  };
  for (int n = 0; n < 60; ++n) {
    TipMove<double, 5> move;
    ASSERT_EQ(move.configure(r.boom, r.truck, r.cfg.stability, r.tip, r.exec.reference), TipChainError::kOk);
    const VecN<double, 5> q0 = draw();
    const Vec3<double> target = tip_of(r, draw());
    const Outcome o = run(move, r, q0, g, TipMoveMode::kStable, target);
    if (move.report().state != TipMoveState::kArrived) continue;
    ++arrived;
    const double dense = dense_min_margin(r, o.visited, g);
    EXPECT_NEAR(move.report().path_min_margin_m, dense, 0.02);
    if (move.report().path_meets_warning) {
      ++met;
      EXPECT_GE(dense, warning - 0.02) << "case " << n;
    }
    if (move.report().path == TipMovePath::kRetractFirst || move.report().path == TipMovePath::kRetractRaiseSlew) {
      ++retracted;
      // The direct line from the same start to the same shape, checked densely.
      const std::vector<VecN<double, 5>> direct = {q0, move.report().q_goal};
      EXPECT_LT(dense_min_margin(r, direct, g), warning + 0.02) << "case " << n;
    }
  }
  EXPECT_GE(arrived, 20);
  EXPECT_GE(met, 10);
  EXPECT_GE(retracted, 1);
}

TEST(TipMove, RebalanceHoldsTheTipAndEndsNoWorseThanItStarted) {
  const Rig<5> r = default_rig(238.5);
  const Vec3<double> g = bt::gravity_in_truck(r.truck.gravity_mps2, 0.0, 0.0);
  int moved = 0;
  for (const VecN<double, 5>& q0 :
       {level_pose(0.5, 0.6, -0.1, 0.0), level_pose(1.5, 0.3, 0.3, 0.6), level_pose(1.2, 0.8, 0.0, 1.1),
        level_pose(3.0, 0.4, 0.2, 1.0), level_pose(2.0, 1.0, 0.0, 0.5), level_pose(0.8, 1.3, -0.2, 0.9),
        level_pose(4.5, 1.1, -0.1, 0.3)}) {
    TipMove<double, 5> move;
    ASSERT_EQ(move.configure(r.boom, r.truck, r.cfg.stability, r.tip, r.exec.reference), TipChainError::kOk);
    const Vec3<double> tip0 = tip_of(r, q0);
    const Outcome o = run(move, r, q0, g, TipMoveMode::kRebalance, Vec3<double>::Zero());
    ASSERT_EQ(move.report().state, TipMoveState::kArrived) << ecu::to_string(move.report().refusal);
    EXPECT_EQ(move.report().path == TipMovePath::kAlongFamily, o.visited.size() > 1);
    moved += o.visited.size() > 1;
    double worst = 0;
    for (std::size_t k = 1; k < o.visited.size(); ++k) {
      for (int i = 0; i <= 200; ++i) {
        const VecN<double, 5> q = o.visited[k - 1] + (i / 200.0) * (o.visited[k] - o.visited[k - 1]);
        worst = std::fmax(worst, (tip_of(r, q) - tip0).norm());
      }
    }
    EXPECT_LE(worst, r.tip.hold_tolerance_m + 1e-6);
    EXPECT_LE(move.report().hold_deviation_m, worst + 1e-12);
    // The held margin at the end against the start's (the envelope's measure).
    bt::StableTipShape<double, 5> s;
    ASSERT_EQ(s.configure(r.boom, r.truck, r.cfg.stability, r.tip.shape), TipChainError::kOk);
    const auto& res = s.solve(tip0, g, q0);
    ASSERT_EQ(res.verdict, bt::TipShapeVerdict::kOk);
    EXPECT_GE(move.report().min_load_ratio, s.naive().min_load_ratio - 1e-12);
  }
  EXPECT_GE(moved, 4);
}

TEST(TipMove, RefusalsSayWhy) {
  const Rig<5> r = default_rig(159.0);
  const Vec3<double> g = bt::gravity_in_truck(r.truck.gravity_mps2, 0.0, 0.0);
  const VecN<double, 5> q0 = level_pose(0.0, 0.5, 0.2, 0.5);
  struct Case {
    Vec3<double> target;
    TipMoveRefusal why;
  };
  for (const Case& c : {Case{Vec3<double>(40.0, 0.0, 3.0), TipMoveRefusal::kOutOfReach},
                        Case{Vec3<double>(5.0, 0.0, -5.0), TipMoveRefusal::kBelowGround},
                        Case{Vec3<double>(NAN, 0.0, 3.0), TipMoveRefusal::kInvalidTarget}}) {
    TipMove<double, 5> move;
    ASSERT_EQ(move.configure(r.boom, r.truck, r.cfg.stability, r.tip, r.exec.reference), TipChainError::kOk);
    (void)run(move, r, q0, g, TipMoveMode::kStable, c.target);
    EXPECT_EQ(move.report().state, TipMoveState::kRefused);
    EXPECT_EQ(move.report().refusal, c.why) << ecu::to_string(move.report().refusal);
  }
  // Not running: refused at once; superseded by a joint set point mid-search.
  TipMove<double, 5> move;
  ASSERT_EQ(move.configure(r.boom, r.truck, r.cfg.stability, r.tip, r.exec.reference), TipChainError::kOk);
  TipMoveTick<double, 5> t;
  t.believed_boom = &r.boom;
  t.q_target = q0;
  t.gravity_slope_truck_mps2 = g;
  t.gravity_attitude_truck_mps2 = g;
  t.state = control::SystemState::kHold;
  VecN<double, 5> sp;
  double T;
  move.request(TipMoveMode::kStable, Vec3<double>(2.0, -6.0, 5.0), 0.0);
  EXPECT_FALSE(move.step(t, sp, T));
  EXPECT_EQ(move.report().refusal, TipMoveRefusal::kNotRunning);
  t.state = control::SystemState::kRun;
  move.request(TipMoveMode::kStable, Vec3<double>(2.0, -6.0, 5.0), 0.0);
  for (int k = 0; k < 10; ++k) EXPECT_FALSE(move.step(t, sp, T));
  EXPECT_EQ(move.report().state, TipMoveState::kSearching);
  move.supersede();
  EXPECT_EQ(move.report().refusal, TipMoveRefusal::kSuperseded);
  // Rebalance from a shape off the level-platform family (the bucket on its stop):
  // the tip cannot be held along it.
  TipMove<double, 5> off;
  ASSERT_EQ(off.configure(r.boom, r.truck, r.cfg.stability, r.tip, r.exec.reference), TipChainError::kOk);
  VecN<double, 5> on_stop = q0;
  on_stop[4] = r.boom.q_min[4];
  (void)run(off, r, on_stop, g, TipMoveMode::kRebalance, Vec3<double>::Zero());
  EXPECT_EQ(off.report().refusal, TipMoveRefusal::kCannotHoldTip) << ecu::to_string(off.report().refusal);
  // A boom without a telescope cannot rebalance.
  const Rig<4> p = make_rig(boomrt::test::paper_machine(), 100.0);
  TipMove<double, 4> paper;
  ASSERT_EQ(paper.configure(p.boom, p.truck, p.cfg.stability, p.tip, p.exec.reference), TipChainError::kOk);
  TipMoveTick<double, 4> t4;
  t4.believed_boom = &p.boom;
  t4.state = control::SystemState::kRun;
  t4.gravity_slope_truck_mps2 = g;
  t4.gravity_attitude_truck_mps2 = g;
  VecN<double, 4> sp4;
  paper.request(TipMoveMode::kRebalance, Vec3<double>::Zero(), 0.0);
  (void)paper.step(t4, sp4, T);
  EXPECT_EQ(paper.report().refusal, TipMoveRefusal::kUnsupported);
}

TEST(TipMove, WorksOnlyOnTicksWithRoomAndACopyGoesOnAsTheOriginal) {
  const Rig<5> r = default_rig(159.0);
  const Vec3<double> g = bt::gravity_in_truck(r.truck.gravity_mps2, 0.0, 0.0);
  const VecN<double, 5> q0 = level_pose(0.0, 0.5, 0.2, 0.5);
  const Vec3<double> target(-2.0, -7.0, 4.0);
  TipMove<double, 5> every, third;
  ASSERT_EQ(every.configure(r.boom, r.truck, r.cfg.stability, r.tip, r.exec.reference), TipChainError::kOk);
  ASSERT_EQ(third.configure(r.boom, r.truck, r.cfg.stability, r.tip, r.exec.reference), TipChainError::kOk);
  const Outcome a = run(every, r, q0, g, TipMoveMode::kStable, target);
  const Outcome b = run(third, r, q0, g, TipMoveMode::kStable, target, 20000, 3);
  ASSERT_EQ(a.visited.size(), b.visited.size());
  for (std::size_t k = 0; k < a.visited.size(); ++k) EXPECT_EQ((a.visited[k] - b.visited[k]).norm(), 0.0);
  EXPECT_EQ(every.counters().units, third.counters().units);
  EXPECT_GT(b.ticks, 2 * a.ticks);

  // A copy taken mid-search, its original then gone, ends as the original did (its
  // search points at its own boom; under ASan a stale pointer would fail here).
  auto original = std::make_unique<TipMove<double, 5>>();
  ASSERT_EQ(original->configure(r.boom, r.truck, r.cfg.stability, r.tip, r.exec.reference), TipChainError::kOk);
  TipMoveTick<double, 5> t;
  t.believed_boom = &r.boom;
  t.q_target = q0;
  t.state = control::SystemState::kRun;
  t.gravity_slope_truck_mps2 = g;
  t.gravity_attitude_truck_mps2 = g;
  VecN<double, 5> sp;
  double T;
  original->request(TipMoveMode::kStable, target, 0.0);
  for (int k = 0; k < 50; ++k) (void)original->step(t, sp, T);
  TipMove<double, 5> copy(*original);
  original.reset();
  for (int k = 0; k < 20000 && copy.report().state != TipMoveState::kArrived; ++k) {
    if (copy.step(t, sp, T)) t.q_target = sp;
  }
  ASSERT_EQ(copy.report().state, TipMoveState::kArrived);
  EXPECT_EQ((copy.report().q_goal - every.report().q_goal).norm(), 0.0);
  EXPECT_EQ(copy.report().path_min_margin_m, every.report().path_min_margin_m);
}

}  // namespace
