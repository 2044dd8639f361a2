#pragma once
// Bucket-tip moves: a tip target (or a request to rebalance) becomes a short list of
// joint set points the executive follows one after the other. In three phases, each
// spread over ticks in units of bounded cost (the EcuNode gives one unit to a tick
// that has room for it, see ecu_node.hpp):
//   searching  the stability-optimal shape for the target (truck::StableTipShape, one
//              candidate or bisection a unit), with the payload the executive believes
//              and the measured attitude;
//   planning   a joint path from the present shape to the chosen one whose static
//              centre-of-pressure margin (the envelope's, of the boom held at each
//              point) stays at or above the envelope's warning level: the first of
//              direct / retract the telescope first / retract, bring the booms to the
//              target's elevation, slew, extend that does (checked every
//              sample_step of joint travel, kSamplesPerUnit points a unit); where
//              none does, the one whose lowest margin is highest. Every point must clear the ground as the shapes do.
//   moving     each waypoint a joint set point at rest (the executive plans it in
//              closed form); the next one when the reference has arrived.
// Rebalance keeps the tip where the reference holds it and moves along the target's
// one-parameter family (the telescope's extension, the present turntable and elbow
// branch: the one whose inverse at the present extension is the present shape, found
// one branch a unit; within the feasible run around the present extension) to its best
// shape: the waypoints are the inverse at evenly spaced extensions, as many (up to
// kMaxWaypoints) as keep the tip within hold_tolerance_m along the joint-space chords
// between them (checked at every sampled point; refused when they do not: near a
// straight elbow a centimetre of extension turns the booms by a tenth of a radian).
// The envelope protection stays on top of every segment. docs/morphing.md has the
// rationale. No heap; fixed sizes.
#include <array>
#include <cmath>
#include <cstdint>

#include "boomrt/control/fault_monitor.hpp"
#include "boomrt/control/reference_limits.hpp"
#include "boomrt/dynamics/boom.hpp"
#include "boomrt/dynamics/tip_kinematics.hpp"
#include "boomrt/truck/stable_tip_shape.hpp"

namespace boomrt::ecu {

enum class TipMoveMode : std::uint8_t { kStable, kNearest, kRebalance };
enum class TipMoveState : std::uint8_t { kIdle, kSearching, kPlanning, kMoving, kArrived, kRefused };
enum class TipMoveRefusal : std::uint8_t {
  kNone,
  kNotRunning,       // not in RUN when asked, or FAULT/INIT on the way
  kInvalidTarget,    // not finite
  kBelowGround,      // below the ground plane plus the clearance
  kOutOfReach,
  kJointLimit,
  kClearance,        // no shape, or no path, clear of the ground
  kUnsupported,      // the boom has no tip-space inverse (or, to rebalance, no free joint)
  kSuperseded,       // a joint set point replaced it
  kReferenceRefused, // the executive refused a waypoint
  kOverload,         // overloaded: the executive refused a margin-reducing waypoint
  kCannotHoldTip,    // rebalance: no path along the family holds the tip within hold_tolerance_m
};
enum class TipMovePath : std::uint8_t { kNone, kDirect, kRetractFirst, kRetractRaiseSlew, kAlongFamily };

const char* to_string(TipMoveState s);
const char* to_string(TipMoveRefusal r);
const char* to_string(TipMovePath p);

template <typename S>
struct TipMoveConfig {
  truck::TipShapeConfig<S> shape{};  // platform angle, clearance, the envelope's warning margin
  S hold_tolerance_m = S(0.002);     // rebalance: the tip's largest deviation along a chord
  S sample_step = S(0.05);           // a path's margin is checked every 0.05 rad (or m) of travel
  S settled_rate = S(0.005);         // arrived: the reference at the goal, every joint slower than this [rad/s or m/s]
};

template <typename S, int N>
struct TipMoveReport {
  TipMoveMode mode = TipMoveMode::kStable;
  TipMoveState state = TipMoveState::kIdle;
  TipMoveRefusal refusal = TipMoveRefusal::kNone;
  TipMovePath path = TipMovePath::kNone;
  bool path_meets_warning = false;   // the path's lowest margin is at or above the warning level
  int segments_left = 0;             // waypoints not yet reached
  Vec3<S> tip_truck_m = Vec3<S>::Zero();  // the target (rebalance: the tip held)
  VecN<S, N> q_goal = VecN<S, N>::Zero();
  S min_load_ratio = S(0);           // of the shape moved to
  S naive_min_load_ratio = S(0);     // of the shape nearest the present joints
  S cop_margin_m = S(0);
  S naive_cop_margin_m = S(0);
  S path_min_margin_m = S(0);        // the lowest static margin along the path taken
  S hold_deviation_m = S(0);         // rebalance: the tip's largest deviation along the path
};

struct TipMoveCounters {
  std::uint32_t requests = 0;
  std::uint32_t refused = 0;
  std::uint32_t arrived = 0;
  std::uint32_t units = 0;           // units of search and planning work done
  std::uint32_t waypoints_issued = 0;
};

// What the tick before says: the executive's last output and the attitude.
template <typename S, int N>
struct TipMoveTick {
  const Model<S, N>* believed_boom = nullptr;  // the boom with the payload believed now
  VecN<S, N> q_estimate = VecN<S, N>::Zero();
  VecN<S, N> qd_estimate = VecN<S, N>::Zero();
  VecN<S, N> q_target = VecN<S, N>::Zero();  // where the reference comes to rest
  bool reference_arrived = true;
  control::SystemState state = control::SystemState::kInit;
  // The ground's slope (the search's quasi-static solve adds the body's lean itself)
  // and the chassis attitude with the lean (the path's margins, as the envelope's).
  Vec3<S> gravity_slope_truck_mps2 = Vec3<S>::Zero();
  Vec3<S> gravity_attitude_truck_mps2 = Vec3<S>::Zero();
  bool waypoint_refused = false;   // the executive refused the waypoint issued last
  bool waypoint_overload = false;  // ... by the overload check
  bool may_work = true;            // the tick has room for one unit of work
};

template <typename S, int N, int K = 49>
class TipMove {
 public:
  static constexpr int kMaxWaypoints = 16;
  static constexpr int kMaxSamplesPerSegment = 64;  // margin and clearance checks a segment
  static constexpr int kSamplesPerUnit = 2;
  using Shape = truck::StableTipShape<S, N, K>;

  TipMove() = default;
  // The search points at model_; a copy points at its own.
  TipMove(const TipMove& o) { *this = o; }
  TipMove& operator=(const TipMove& o);

  TipChainError configure(const Model<S, N>& boom, const truck::TruckModel<S>& truck,
                          const truck::StabilityThresholds<S>& thresholds, const TipMoveConfig<S>& config,
                          const control::ReferenceLimits<S, N>& limits);

  // A new request (it replaces any other); the next step() starts it.
  void request(TipMoveMode mode, const Vec3<S>& tip_truck_m, S move_time_s);
  // A joint set point took over: an active request ends refused (kSuperseded).
  void supersede();
  bool active() const {
    return report_.state == TipMoveState::kSearching || report_.state == TipMoveState::kPlanning ||
           report_.state == TipMoveState::kMoving;
  }

  // One tick. True when `set_point` (and `move_time_s`) is a waypoint for the
  // executive's next step.
  bool step(const TipMoveTick<S, N>& t, VecN<S, N>& set_point, S& move_time_s);

  const TipMoveReport<S, N>& report() const { return report_; }
  const TipMoveCounters& counters() const { return counters_; }
  const Shape& search() const { return search_; }
  int waypoints() const { return waypoints_; }
  const VecN<S, N>& waypoint(int k) const { return path_[static_cast<std::size_t>(k)]; }

 private:
  enum class Phase : std::uint8_t { kBranch, kFamily, kCheck };
  void refuse(TipMoveRefusal why);
  void start(const TipMoveTick<S, N>& t);
  void search_unit(const TipMoveTick<S, N>& t);
  void branch_unit();
  void family_unit();
  void check_unit();
  bool next_path();
  bool choose_rebalance_goal();
  void take(bool best);
  int points_in(const VecN<S, N>& a, const VecN<S, N>& b) const;
  void sample(const VecN<S, N>& q, S& margin, S& clearance, S& deviation);
  Vec3<S> tip_truck(const VecN<S, N>& q) const;

  const truck::TruckModel<S>* truck_ = nullptr;
  TipMoveConfig<S> config_{};
  control::ReferenceLimits<S, N> limits_{};
  truck::StabilityThresholds<S> thresholds_{};
  TipChainError chain_error_ = TipChainError::kTooFewJoints;  // until configured
  Model<S, N> model_{};  // the believed boom, as at the request's start
  Data<S, N> data_{};
  Shape search_{};

  TipMoveMode mode_ = TipMoveMode::kStable;
  Vec3<S> target_ = Vec3<S>::Zero();
  S move_time_s_ = S(0);
  bool pending_ = false;
  Phase phase_ = Phase::kCheck;
  Vec3<S> slope_gravity_ = Vec3<S>::Zero();
  Vec3<S> attitude_gravity_ = Vec3<S>::Zero();
  VecN<S, N> q_start_ = VecN<S, N>::Zero();

  // The path under check, then the one taken.
  std::array<VecN<S, N>, kMaxWaypoints> path_{};
  int waypoints_ = 0;
  TipMovePath kind_ = TipMovePath::kNone;
  int segment_ = 0;  // checking: the segment sampled; moving: the next waypoint
  int point_ = 0;
  std::array<S, kMaxWaypoints> segment_time_s_{};
  S path_min_ = S(0);
  S path_deviation_ = S(0);
  S floor_m_ = S(0);  // the lowest a path may take the boom: the clearance, or the start's
  bool path_clear_ = true;
  // The best path checked so far, when none has met the warning level yet.
  std::array<VecN<S, N>, kMaxWaypoints> best_path_{};
  int best_waypoints_ = 0;
  TipMovePath best_kind_ = TipMovePath::kNone;
  S best_min_ = S(0);
  // Rebalance: the family's branch and the extensions of its waypoints.
  TurntableBranch turntable_ = TurntableBranch::kFront;
  ElbowBranch elbow_ = ElbowBranch::kUp;
  S family_from_m_ = S(0), family_to_m_ = S(0);
  int family_next_ = 0;
  int branch_probe_ = 0;
  S branch_distance_ = S(0);
  int family_count_ = 0;

  TipMoveReport<S, N> report_{};
  TipMoveCounters counters_{};
};

}  // namespace boomrt::ecu

#include "boomrt/ecu/tip_move_impl.hpp"

namespace boomrt::ecu {

// The shipped booms' tip moves: src/ecu defines them (EXTERN empty), every other user
// links that code.
#define BOOMRT_TIP_MOVE_INSTANTIATION(EXTERN, S, N) EXTERN template class TipMove<S, N>;
#define BOOMRT_SHIPPED_TIP_MOVES(EXTERN) BOOMRT_FOR_EACH_SHIPPED_BOOM(BOOMRT_TIP_MOVE_INSTANTIATION, EXTERN)

BOOMRT_SHIPPED_TIP_MOVES(extern)

}  // namespace boomrt::ecu
