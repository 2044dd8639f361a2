#pragma once
// Template definitions of TipMove (tip_move.hpp).
#include <algorithm>
#include <limits>

#include "boomrt/ecu/tip_move.hpp"
#include "boomrt/truck/boom_load_cases.hpp"
#include "boomrt/truck/stability.hpp"

namespace boomrt::ecu {

inline const char* to_string(TipMoveState s) {
  switch (s) {
    case TipMoveState::kIdle: return "idle";
    case TipMoveState::kSearching: return "searching";
    case TipMoveState::kPlanning: return "planning";
    case TipMoveState::kMoving: return "moving";
    case TipMoveState::kArrived: return "arrived";
    case TipMoveState::kRefused: return "refused";
  }
  return "?";
}

inline const char* to_string(TipMoveRefusal r) {
  switch (r) {
    case TipMoveRefusal::kNone: return "none";
    case TipMoveRefusal::kNotRunning: return "not-running";
    case TipMoveRefusal::kInvalidTarget: return "invalid-target";
    case TipMoveRefusal::kBelowGround: return "below-ground";
    case TipMoveRefusal::kOutOfReach: return "out-of-reach";
    case TipMoveRefusal::kJointLimit: return "joint-limit";
    case TipMoveRefusal::kClearance: return "clearance";
    case TipMoveRefusal::kUnsupported: return "unsupported";
    case TipMoveRefusal::kSuperseded: return "superseded";
    case TipMoveRefusal::kReferenceRefused: return "reference-refused";
    case TipMoveRefusal::kOverload: return "overload";
    case TipMoveRefusal::kCannotHoldTip: return "cannot-hold-tip";
  }
  return "?";
}

inline const char* to_string(TipMovePath p) {
  switch (p) {
    case TipMovePath::kNone: return "none";
    case TipMovePath::kDirect: return "direct";
    case TipMovePath::kRetractFirst: return "retract-first";
    case TipMovePath::kRetractRaiseSlew: return "retract-raise-slew";
    case TipMovePath::kAlongFamily: return "along-family";
  }
  return "?";
}

namespace detail {
inline TipMoveRefusal refusal_for(truck::TipShapeVerdict v) {
  switch (v) {
    case truck::TipShapeVerdict::kOk: return TipMoveRefusal::kNone;
    case truck::TipShapeVerdict::kNotConfigured: return TipMoveRefusal::kUnsupported;
    case truck::TipShapeVerdict::kInvalidTarget: return TipMoveRefusal::kInvalidTarget;
    case truck::TipShapeVerdict::kBelowGround: return TipMoveRefusal::kBelowGround;
    case truck::TipShapeVerdict::kOutOfReach: return TipMoveRefusal::kOutOfReach;
    case truck::TipShapeVerdict::kJointLimit: return TipMoveRefusal::kJointLimit;
    case truck::TipShapeVerdict::kClearance: return TipMoveRefusal::kClearance;
  }
  return TipMoveRefusal::kUnsupported;
}
}  // namespace detail

template <typename S, int N, int K>
TipMove<S, N, K>& TipMove<S, N, K>::operator=(const TipMove& o) {
  if (this == &o) return *this;
  truck_ = o.truck_;
  config_ = o.config_;
  limits_ = o.limits_;
  thresholds_ = o.thresholds_;
  chain_error_ = o.chain_error_;
  model_ = o.model_;
  data_ = o.data_;
  search_ = o.search_;
  search_.rebind(model_);
  mode_ = o.mode_;
  target_ = o.target_;
  move_time_s_ = o.move_time_s_;
  pending_ = o.pending_;
  phase_ = o.phase_;
  slope_gravity_ = o.slope_gravity_;
  attitude_gravity_ = o.attitude_gravity_;
  q_start_ = o.q_start_;
  path_ = o.path_;
  waypoints_ = o.waypoints_;
  kind_ = o.kind_;
  segment_ = o.segment_;
  point_ = o.point_;
  segment_time_s_ = o.segment_time_s_;
  path_min_ = o.path_min_;
  path_deviation_ = o.path_deviation_;
  floor_m_ = o.floor_m_;
  path_clear_ = o.path_clear_;
  best_path_ = o.best_path_;
  best_waypoints_ = o.best_waypoints_;
  best_kind_ = o.best_kind_;
  best_min_ = o.best_min_;
  turntable_ = o.turntable_;
  elbow_ = o.elbow_;
  family_from_m_ = o.family_from_m_;
  family_to_m_ = o.family_to_m_;
  family_next_ = o.family_next_;
  branch_probe_ = o.branch_probe_;
  branch_distance_ = o.branch_distance_;
  family_count_ = o.family_count_;
  report_ = o.report_;
  counters_ = o.counters_;
  return *this;
}

template <typename S, int N, int K>
TipChainError TipMove<S, N, K>::configure(const Model<S, N>& boom, const truck::TruckModel<S>& truck,
                                          const truck::StabilityThresholds<S>& thresholds,
                                          const TipMoveConfig<S>& config,
                                          const control::ReferenceLimits<S, N>& limits) {
  truck_ = &truck;
  config_ = config;
  limits_ = limits;
  thresholds_ = thresholds;
  model_ = boom;
  chain_error_ = search_.configure(model_, truck, thresholds, config.shape);
  pending_ = false;
  report_ = TipMoveReport<S, N>{};
  return chain_error_;
}

template <typename S, int N, int K>
void TipMove<S, N, K>::request(TipMoveMode mode, const Vec3<S>& tip_truck_m, S move_time_s) {
  mode_ = mode;
  target_ = tip_truck_m;
  move_time_s_ = move_time_s;
  pending_ = true;
  ++counters_.requests;
  // Searching from now on, as the status reports it; started on a tick with room.
  report_ = TipMoveReport<S, N>{};
  report_.mode = mode;
  report_.tip_truck_m = tip_truck_m;
  report_.state = TipMoveState::kSearching;
}

template <typename S, int N, int K>
void TipMove<S, N, K>::supersede() {
  pending_ = false;
  if (active()) refuse(TipMoveRefusal::kSuperseded);
}

template <typename S, int N, int K>
void TipMove<S, N, K>::refuse(TipMoveRefusal why) {
  report_.state = TipMoveState::kRefused;
  report_.refusal = why;
  report_.segments_left = 0;
  ++counters_.refused;
}

// Where q puts the tip, truck axes: the search's own forward kinematics (its boom is
// model_).
template <typename S, int N, int K>
Vec3<S> TipMove<S, N, K>::tip_truck(const VecN<S, N>& q) const {
  Vec3<S> tip;
  (void)search_.clearance_of(q, tip);
  return tip;
}

template <typename S, int N, int K>
void TipMove<S, N, K>::start(const TipMoveTick<S, N>& t) {
  report_ = TipMoveReport<S, N>{};
  report_.mode = mode_;
  report_.tip_truck_m = target_;
  report_.state = TipMoveState::kSearching;
  if (t.state != control::SystemState::kRun) return refuse(TipMoveRefusal::kNotRunning);
  const bool no_chain = chain_error_ != TipChainError::kOk || t.believed_boom == nullptr;
  if (no_chain || (mode_ == TipMoveMode::kRebalance && !search_.chain().has_free_joint())) {
    return refuse(TipMoveRefusal::kUnsupported);
  }
  model_ = *t.believed_boom;  // the payload believed now, for the whole request
  slope_gravity_ = t.gravity_slope_truck_mps2;
  attitude_gravity_ = t.gravity_attitude_truck_mps2;
  q_start_ = t.q_target;
  if (mode_ == TipMoveMode::kRebalance) {
    target_ = tip_truck(q_start_);
    report_.tip_truck_m = target_;
  }
  const truck::TipShapeVerdict v = search_.begin(target_, slope_gravity_, q_start_);
  if (v != truck::TipShapeVerdict::kOk) refuse(detail::refusal_for(v));
}

template <typename S, int N, int K>
bool TipMove<S, N, K>::step(const TipMoveTick<S, N>& t, VecN<S, N>& set_point, S& move_time_s) {
  // A request starts on a tick with room, like every unit (its start copies the boom
  // and begins the search).
  if (pending_) {
    if (!t.may_work) return false;
    pending_ = false;
    start(t);
    return false;
  }
  const bool fault_or_init = t.state == control::SystemState::kFault || t.state == control::SystemState::kInit;
  switch (report_.state) {
    case TipMoveState::kSearching:
    case TipMoveState::kPlanning:
      // The shape and path are for the boom at rest where it was: any other state
      // leaves them stale.
      if (t.state != control::SystemState::kRun) {
        refuse(TipMoveRefusal::kNotRunning);
        return false;
      }
      if (!t.may_work) return false;
      ++counters_.units;
      if (report_.state == TipMoveState::kSearching) {
        search_unit(t);
      } else if (phase_ == Phase::kBranch) {
        branch_unit();
      } else if (phase_ == Phase::kFamily) {
        family_unit();
      } else {
        check_unit();
      }
      return false;
    case TipMoveState::kMoving:
      if (fault_or_init) {
        refuse(TipMoveRefusal::kNotRunning);
        return false;
      }
      if (t.waypoint_refused) {
        refuse(t.waypoint_overload ? TipMoveRefusal::kOverload : TipMoveRefusal::kReferenceRefused);
        return false;
      }
      // HOLD: the executive resumes the segment when back in RUN.
      if (t.state != control::SystemState::kRun || !t.reference_arrived) return false;
      // Arrived: the reference at the goal and the boom come to rest on it.
      if (segment_ >= waypoints_ && !(t.qd_estimate.cwiseAbs().maxCoeff() <= config_.settled_rate)) return false;
      if (segment_ >= waypoints_) {
        report_.state = TipMoveState::kArrived;
        report_.segments_left = 0;
        ++counters_.arrived;
        return false;
      }
      set_point = path_[static_cast<std::size_t>(segment_)];
      move_time_s = segment_time_s_[static_cast<std::size_t>(segment_)];
      report_.segments_left = waypoints_ - segment_;
      ++segment_;
      ++counters_.waypoints_issued;
      return true;
    default: return false;
  }
}

template <typename S, int N, int K>
void TipMove<S, N, K>::search_unit(const TipMoveTick<S, N>& t) {
  (void)t;
  if (!search_.step(1)) return;
  const truck::TipShapeResult<S, N>& r = search_.result();
  if (r.verdict != truck::TipShapeVerdict::kOk) return refuse(detail::refusal_for(r.verdict));
  const truck::TipShape<S, N>& naive = search_.naive();
  report_.naive_min_load_ratio = naive.min_load_ratio;
  report_.naive_cop_margin_m = naive.cop_margin_m;
  report_.state = TipMoveState::kPlanning;
  if (mode_ == TipMoveMode::kRebalance) {
    phase_ = Phase::kBranch;
    branch_probe_ = 0;
    branch_distance_ = std::numeric_limits<S>::infinity();
    return;
  }
  const truck::TipShape<S, N>& goal = mode_ == TipMoveMode::kNearest ? naive : search_.chosen();
  report_.q_goal = goal.q;
  report_.min_load_ratio = goal.min_load_ratio;
  report_.cop_margin_m = goal.cop_margin_m;
  kind_ = TipMovePath::kNone;
  best_waypoints_ = -1;
  phase_ = Phase::kCheck;
  (void)next_path();
}

// Rebalance: the branch the present shape is on, one inverse at the present extension a
// unit (four units). A shape on none (its platform not at the configured pitch, say)
// is not on the family: the tip cannot be held along it.
template <typename S, int N, int K>
void TipMove<S, N, K>::branch_unit() {
  const TurntableBranch turntable = (branch_probe_ & 1) != 0 ? TurntableBranch::kBack : TurntableBranch::kFront;
  const ElbowBranch elbow = (branch_probe_ & 2) != 0 ? ElbowBranch::kDown : ElbowBranch::kUp;
  const Vec3<S> target0 = model_.R_mount.transpose() * (target_ - model_.mount_position_m);
  VecN<S, N> q;
  const TipSolveStatus st = search_.chain().solve(target0, config_.shape.platform_rad,
                                                  q_start_[search_.chain().free_joint()], turntable, elbow, q);
  const S d = st == TipSolveStatus::kOk ? (q - q_start_).squaredNorm() : std::numeric_limits<S>::infinity();
  if (d < branch_distance_) {
    branch_distance_ = d;
    turntable_ = turntable;
    elbow_ = elbow;
  }
  if (++branch_probe_ < Shape::kBranches) return;
  // 1e-4 rad (or m) in every joint (float's inverse is good to ~1e-5): the present
  // shape is a member of the family; the other branches differ by tenths.
  if (!(branch_distance_ <= S(N) * S(1e-8))) return refuse(TipMoveRefusal::kCannotHoldTip);
  if (!choose_rebalance_goal()) return;
  phase_ = Phase::kFamily;
  waypoints_ = 0;
  family_next_ = 1;
}

// The present branch's best shape within the feasible run of scan samples around the
// present extension (and the run's bisected ends): the family can be followed there
// without leaving the limits or the clearance.
template <typename S, int N, int K>
bool TipMove<S, N, K>::choose_rebalance_goal() {
  constexpr int kBranches = Shape::kBranches;
  const int b = (turntable_ == TurntableBranch::kBack ? 1 : 0) | (elbow_ == ElbowBranch::kDown ? 2 : 0);
  const int e = search_.chain().free_joint();
  const S lo = search_.chain().free_min(), hi = search_.chain().free_max();
  const S spacing = (hi - lo) / S(K - 1);
  const S d_now = q_start_[e];
  int j0 = static_cast<int>(std::lround((d_now - lo) / spacing));
  j0 = j0 < 0 ? 0 : (j0 > K - 1 ? K - 1 : j0);
  auto scan = [&](int j) -> const truck::TipShape<S, N>& { return search_.candidate(j * kBranches + b); };
  int first = j0, last = j0;
  while (first > 0 && scan(first - 1).feasible) --first;
  while (last < K - 1 && scan(last + 1).feasible) ++last;
  // The run's ends, bisected: the boundary slots of branch b when they border it.
  const S run_lo = (scan(first).feasible ? scan(first).extension_m : d_now) - spacing;
  const S run_hi = (scan(last).feasible ? scan(last).extension_m : d_now) + spacing;
  // The search's rule over these candidates: the best of those at or above the
  // warning level, else the best of all.
  const int scan_count = K * kBranches;
  const truck::TipShape<S, N>* best_any = nullptr;
  const truck::TipShape<S, N>* best_warned = nullptr;
  for (int k = 0; k < scan_count + Shape::kBoundarySlots; ++k) {
    const bool in_scan = k < scan_count;
    if (in_scan ? (k % kBranches != b || k / kBranches < first || k / kBranches > last)
                : ((k - scan_count) / 2 != b)) {
      continue;
    }
    const truck::TipShape<S, N>& c = search_.candidate(k);
    if (!c.feasible || c.extension_m < run_lo || c.extension_m > run_hi) continue;
    if (best_any == nullptr || truck::stands_better(c, *best_any)) best_any = &c;
    const bool warned = c.cop_margin_m >= config_.shape.warning_margin_m;
    if (warned && (best_warned == nullptr || truck::stands_better(c, *best_warned))) best_warned = &c;
  }
  const truck::TipShape<S, N>* best = best_warned != nullptr ? best_warned : best_any;
  if (best == nullptr) {
    refuse(TipMoveRefusal::kClearance);  // the present shape has no feasible neighbour
    return false;
  }
  report_.q_goal = best->q;
  report_.min_load_ratio = best->min_load_ratio;
  report_.cop_margin_m = best->cop_margin_m;
  family_from_m_ = d_now;
  family_to_m_ = best->extension_m;
  return true;
}

// Rebalance: one waypoint of the family a unit (one closed-form inverse). The first
// unit sets their number: the joint-space chord from the start to the goal strays
// from the tip by about its midpoint's deviation, and m chords by 1/m^2 of it, so m
// is what brings that to half the tolerance (the check verifies the whole path).
template <typename S, int N, int K>
void TipMove<S, N, K>::family_unit() {
  if (family_next_ == 1) {  // first pass: the count
    ++family_next_;
    const S dev = (tip_truck(VecN<S, N>(S(0.5) * (q_start_ + report_.q_goal))) - target_).norm();
    const S m = std::ceil(std::sqrt(dev / (S(0.5) * config_.hold_tolerance_m)));
    family_count_ = !(m >= S(1)) ? 1 : (m > S(kMaxWaypoints) ? kMaxWaypoints : static_cast<int>(m));
    if (family_to_m_ == family_from_m_ && (report_.q_goal - q_start_).squaredNorm() == S(0)) family_count_ = 0;
  }
  const int m = family_count_;
  const int k = family_next_ - 1;  // the waypoint this unit solves, 1..m
  if (k <= m) {
    VecN<S, N>& q = path_[static_cast<std::size_t>(k - 1)];
    if (k == m) {
      q = report_.q_goal;
    } else {
      const S d = family_from_m_ + (family_to_m_ - family_from_m_) * S(k) / S(m);
      const Vec3<S> target0 = model_.R_mount.transpose() * (target_ - model_.mount_position_m);
      if (search_.chain().solve(target0, config_.shape.platform_rad, d, turntable_, elbow_, q) != TipSolveStatus::kOk) {
        return refuse(TipMoveRefusal::kJointLimit);
      }
    }
    ++family_next_;
    if (k < m) return;
  }
  waypoints_ = m;
  kind_ = TipMovePath::kAlongFamily;
  best_waypoints_ = -1;
  segment_ = 0;
  point_ = 0;
  path_min_ = std::numeric_limits<S>::infinity();
  path_deviation_ = S(0);
  path_clear_ = true;
  floor_m_ = S(0);
  phase_ = Phase::kCheck;
  if (m == 0) take(false);
}

// The next candidate path from q_start_ to the goal; false when none is left.
template <typename S, int N, int K>
bool TipMove<S, N, K>::next_path() {
  const int e = search_.chain().free_joint();
  const VecN<S, N>& goal = report_.q_goal;
  VecN<S, N> a = q_start_, b = goal;
  switch (kind_) {
    case TipMovePath::kNone:
      kind_ = TipMovePath::kDirect;
      path_[0] = goal;
      waypoints_ = 1;
      break;
    case TipMovePath::kDirect:
      if (e < 0) return false;
      kind_ = TipMovePath::kRetractFirst;
      a[e] = limits_.q_min[e];
      b[e] = limits_.q_min[e];
      path_[0] = a;
      path_[1] = b;
      path_[2] = goal;
      waypoints_ = 3;
      break;
    case TipMovePath::kRetractFirst: {
      kind_ = TipMovePath::kRetractRaiseSlew;
      a[e] = limits_.q_min[e];
      b[e] = limits_.q_min[e];
      VecN<S, N> raised = b;
      raised[0] = q_start_[0];  // the turntable where it is: raise or lower, then slew
      path_[0] = a;
      path_[1] = raised;
      path_[2] = b;
      path_[3] = goal;
      waypoints_ = 4;
      break;
    }
    default: return false;
  }
  segment_ = 0;
  point_ = 0;
  path_min_ = std::numeric_limits<S>::infinity();
  path_deviation_ = S(0);
  path_clear_ = true;
  return true;
}

template <typename S, int N, int K>
void TipMove<S, N, K>::sample(const VecN<S, N>& q, S& margin, S& clearance, S& deviation) {
  margin = truck::applied_cop_margin(*truck_, truck::held_boom_cg_wrench(model_, data_, q, attitude_gravity_),
                                     attitude_gravity_);
  Vec3<S> tip;
  clearance = search_.clearance_of(q, tip);  // one forward kinematics for both
  deviation = (tip - target_).norm();
}

// The points a segment is checked at: one every sample_step of its largest joint
// travel (rad or m), at least one (its end), at most kMaxSamplesPerSegment.
template <typename S, int N, int K>
int TipMove<S, N, K>::points_in(const VecN<S, N>& a, const VecN<S, N>& b) const {
  const S n = std::ceil((b - a).cwiseAbs().maxCoeff() / config_.sample_step);
  return !(n >= S(1)) ? 1 : (n > S(kMaxSamplesPerSegment) ? kMaxSamplesPerSegment : static_cast<int>(n));
}

// kSamplesPerUnit points of the path under check, the start's own among them on a
// path's first unit (so no unit samples more). The start's own clearance is the
// floor when it is below the configured one (a boom on its rest may sit lower).
template <typename S, int N, int K>
void TipMove<S, N, K>::check_unit() {
  int n = 0;
  if (segment_ == 0 && point_ == 0) {
    S m = S(0), d = S(0);
    sample(q_start_, m, floor_m_, d);
    floor_m_ = std::fmin(floor_m_, config_.shape.clearance_m);
    path_min_ = m;
    point_ = 1;
    n = 1;
  }
  for (; n < kSamplesPerUnit && segment_ < waypoints_; ++n) {
    const VecN<S, N>& a = segment_ == 0 ? q_start_ : path_[static_cast<std::size_t>(segment_ - 1)];
    const VecN<S, N>& b = path_[static_cast<std::size_t>(segment_)];
    const int points = points_in(a, b);
    const S s = S(point_) / S(points);
    S margin = S(0), clearance = S(0), deviation = S(0);
    sample(a + s * (b - a), margin, clearance, deviation);
    path_min_ = std::fmin(path_min_, margin);
    path_clear_ = path_clear_ && clearance >= floor_m_;
    path_deviation_ = std::fmax(path_deviation_, deviation);
    if (++point_ > points) {
      point_ = 1;
      ++segment_;
    }
  }
  if (segment_ < waypoints_) return;
  if (kind_ == TipMovePath::kAlongFamily) {
    // One path only: it must hold the tip (else denser, while it may) and clear the ground.
    const bool holds = path_deviation_ <= config_.hold_tolerance_m;
    if (!holds && path_clear_ && family_count_ < kMaxWaypoints) {
      const S more = std::ceil(S(family_count_) * std::sqrt(path_deviation_ / (S(0.5) * config_.hold_tolerance_m)));
      family_count_ = more > S(kMaxWaypoints) ? kMaxWaypoints : std::max(family_count_ + 1, static_cast<int>(more));
      family_next_ = 2;  // the count stands: the waypoints again
      phase_ = Phase::kFamily;
      return;
    }
    if (!holds) return refuse(TipMoveRefusal::kCannotHoldTip);
    if (!path_clear_) return refuse(TipMoveRefusal::kClearance);
    return take(false);
  }
  const S warning = config_.shape.warning_margin_m;
  if (path_clear_ && path_min_ >= warning) return take(false);
  if (path_clear_ && (best_waypoints_ < 0 || path_min_ > best_min_)) {
    best_path_ = path_;
    best_waypoints_ = waypoints_;
    best_kind_ = kind_;
    best_min_ = path_min_;
  }
  if (next_path()) return;
  if (best_waypoints_ < 0) return refuse(TipMoveRefusal::kClearance);
  take(true);
}

// The path to follow: the one just checked, or the best one kept. Each segment's
// time is its share of the move time by its slowest joint's distance at its rate
// limit (0 when the move time is: as fast as the limits allow).
template <typename S, int N, int K>
void TipMove<S, N, K>::take(bool best) {
  if (best) {
    path_ = best_path_;
    waypoints_ = best_waypoints_;
    kind_ = best_kind_;
    path_min_ = best_min_;
  }
  S total = S(0);
  std::array<S, kMaxWaypoints> weight{};
  for (int k = 0; k < waypoints_; ++k) {
    const VecN<S, N>& a = k == 0 ? q_start_ : path_[static_cast<std::size_t>(k - 1)];
    const VecN<S, N>& b = path_[static_cast<std::size_t>(k)];
    S w = S(0);
    for (int i = 0; i < N; ++i) w = std::fmax(w, std::fabs(b[i] - a[i]) / limits_.qd_max[i]);
    weight[static_cast<std::size_t>(k)] = w;
    total += w;
  }
  for (int k = 0; k < waypoints_; ++k) {
    const auto u = static_cast<std::size_t>(k);
    segment_time_s_[u] = total > S(0) ? move_time_s_ * weight[u] / total : S(0);
  }
  report_.path = waypoints_ == 0 ? TipMovePath::kNone : kind_;
  report_.path_min_margin_m = waypoints_ == 0 ? report_.cop_margin_m : path_min_;
  report_.path_meets_warning = !best && report_.path_min_margin_m >= config_.shape.warning_margin_m;
  report_.hold_deviation_m = kind_ == TipMovePath::kAlongFamily ? path_deviation_ : S(0);
  report_.segments_left = waypoints_;
  report_.state = TipMoveState::kMoving;
  segment_ = 0;
}

}  // namespace boomrt::ecu
