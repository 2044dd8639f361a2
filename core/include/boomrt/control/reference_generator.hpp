#pragma once
// Reference generator: moves all joints together from the current reference state
// to a set point in a given time, within per-joint position, velocity and
// acceleration limits. The paper's step set points leave the motion time to the
// controller gains; this makes it a parameter.
//
// Each move is one quintic per joint, from the current reference (q0, qd0, qdd0) to
// (q1, 0, 0), all joints sharing one duration T, so they start and arrive together.
// T is the requested duration, raised to the shortest time in which every joint's
// quintic keeps |qd| <= qd_max, |qdd| <= qdd_max and q_min <= q <= q_max:
//   - from rest (qd0 = qdd0 = 0) the bound is closed form: the rest-to-rest quintic
//     peaks at |qd| = 15/8 |D| / T and |qdd| = 10/sqrt(3) |D| / T^2 and stays between
//     q0 and q1, so T >= max(15/8 |D| / qd_max, sqrt(10/sqrt(3) |D| / qdd_max));
//   - in motion (a new set point mid-move) the candidates T_k = T_0 * growth^k,
//     k < kCandidates, are checked in turn: each joint's velocity, acceleration and
//     position extremes are found exactly (jerk roots in closed form, the other
//     extrema by bisection on the monotonic pieces between them) and the first
//     candidate that keeps every limit wins. If none does, the command is refused and
//     the current move goes on (a bounded, counted refusal; once at rest a move to any
//     in-range target is always possible). The search runs in bounded increments
//     over the next kReplanSteps steps (replan_search.hpp), from the state the
//     current move reaches on the last of them, where the new move then begins: the
//     reference stays continuous, and the costliest tick stays near the steady one.
// step(dt) costs one polynomial per joint, plus a bounded share of a search; step(dt, scale)
// slows the motion by `scale` (envelope protection). A replan starts from the
// reference as it moves (q and the scaled qd, qdd): a stopped reference is at rest.
#include <cmath>
#include <cstdint>

#include "boomrt/control/joint_mask.hpp"
#include "boomrt/control/quintic.hpp"
#include "boomrt/control/reference_limits.hpp"
#include "boomrt/control/replan_search.hpp"
#include "boomrt/dynamics/types.hpp"

namespace boomrt::control {

enum class ReferenceStatus : unsigned char {
  kOk,                 // move planned (its duration may be longer than requested)
  kTargetNonFinite,    // refused, current move continues
  kTargetOutOfRange,   // refused: outside [q_min, q_max]
  kBadDuration,        // refused: duration not finite or negative
  kReplanInfeasible,   // refused: no duration keeps the limits from the current state
  kBadDt,              // step(): dt not finite or negative, reference not advanced
};

template <typename S, int N>
struct ReferenceSample {
  VecN<S, N> q = VecN<S, N>::Zero();
  VecN<S, N> qd = VecN<S, N>::Zero();
  VecN<S, N> qdd = VecN<S, N>::Zero();
  bool arrived = true;  // the move is complete (the reference sits at the set point)
};

struct ReferenceCounters {
  std::uint32_t moves_planned = 0;
  std::uint32_t duration_stretched = 0;  // planned longer than requested to keep limits
  std::uint32_t refused_non_finite = 0;
  std::uint32_t refused_out_of_range = 0;
  std::uint32_t refused_bad_duration = 0;
  std::uint32_t refused_infeasible = 0;
  std::uint32_t bad_dt = 0;
};

inline const char* to_string(ReferenceStatus s) {
  switch (s) {
    case ReferenceStatus::kOk: return "ok";
    case ReferenceStatus::kTargetNonFinite: return "set point is not finite";
    case ReferenceStatus::kTargetOutOfRange: return "set point outside the joint limits";
    case ReferenceStatus::kBadDuration: return "duration must be finite and >= 0";
    case ReferenceStatus::kReplanInfeasible:
      return "no duration keeps the limits from the current motion; move not changed";
    case ReferenceStatus::kBadDt: return "dt must be finite and >= 0";
  }
  return "unknown reference status";
}

template <typename S, int N>
class ReferenceGenerator {
 public:
  using Search = ReplanSearch<S, N>;
  static constexpr int kCandidates = Search::kCandidates;
  static constexpr double kGrowth = Search::kGrowth;
  // (candidate, joint) checks per step(): a replan's share of one tick. Two keep the
  // costliest tick within 2x the steady one (docs/runtime.md has the counts).
  static constexpr int kEvaluationsPerStep = 2;
  // A replan in motion takes effect this many steps after its command, whatever the
  // search finds (so its start state is known at the command): 30 steps for 5 joints,
  // 30 ms at 1 kHz.
  static constexpr int kReplanSteps =
      (Search::kMaxEvaluations + kEvaluationsPerStep - 1) / kEvaluationsPerStep;

  ReferenceConfigError configure(const ReferenceLimits<S, N>& limits) {
    const ReferenceConfigError e = validate(limits);
    if (e == ReferenceConfigError::kOk) limits_ = limits;
    return e;
  }

  // At rest at q (clamped into the limits): the state at start-up or after a fault
  // reset. A replan still being searched is dropped.
  void reset(const VecN<S, N>& q) {
    for (int i = 0; i < N; ++i) {
      const S qi = is_finite(q[i]) ? q[i] : S(0.5) * (limits_.q_min[i] + limits_.q_max[i]);
      current_.q[i] = std::fmin(std::fmax(qi, limits_.q_min[i]), limits_.q_max[i]);
    }
    current_.qd.setZero();
    current_.qdd.setZero();
    path_qd_.setZero();
    path_qdd_.setZero();
    current_.arrived = true;
    target_ = current_.q;
    hold_at(current_.q);
    pending_steps_ = 0;
    search_.cancel();
  }

  // Start a move from the current reference state to `target`, arriving after
  // `duration_s` (or later, if the limits need more time). At rest the move is
  // planned now. In motion it is accepted (kOk) and planned over the next
  // kReplanSteps steps from the state the reference will have then (the current move
  // goes on meanwhile; see planning()); if no duration keeps the limits, that step
  // reports kReplanInfeasible and the current move goes on.
  ReferenceStatus command(const VecN<S, N>& target, S duration_s) {
    for (int i = 0; i < N; ++i) {
      if (!is_finite(target[i])) {
        ++counters_.refused_non_finite;
        return ReferenceStatus::kTargetNonFinite;
      }
      if (target[i] < limits_.q_min[i] || target[i] > limits_.q_max[i]) {
        ++counters_.refused_out_of_range;
        return ReferenceStatus::kTargetOutOfRange;
      }
    }
    if (!is_finite(duration_s) || duration_s < S(0)) {
      ++counters_.refused_bad_duration;
      return ReferenceStatus::kBadDuration;
    }
    bool at_rest = true;
    for (int i = 0; i < N; ++i) at_rest = at_rest && current_.qd[i] == S(0) && current_.qdd[i] == S(0);
    pending_duration_s_ = duration_s;
    if (at_rest) {
      pending_steps_ = 0;
      const S T = first_replan_candidate(limits_, current_.q, current_.qd, target, duration_s, true);
      adopt(current_.q, current_.qd, current_.qdd, target, T, S(0));
      return ReferenceStatus::kOk;
    }
    // In motion: the start is where the current move will be after kReplanSteps steps
    // of the last step's dt and scale.
    adopt_at_s_ = std::fmin(t_s_ + last_scale_ * last_dt_s_ * S(kReplanSteps), duration_s_);
    VecN<S, N> q0, qd0, qdd0;
    const bool done = !(adopt_at_s_ < duration_s_);
    const S s2 = last_scale_ * last_scale_;
    for (int i = 0; i < N; ++i) {
      const Quintic<S>& p = poly_[static_cast<unsigned>(i)];
      q0[i] = done ? target_[i] : p.pos(adopt_at_s_);
      qd0[i] = done ? S(0) : last_scale_ * p.vel(adopt_at_s_);
      qdd0[i] = done ? S(0) : s2 * p.acc(adopt_at_s_);
    }
    const S T0 = first_replan_candidate(limits_, q0, qd0, target, duration_s, done);
    if (done) {
      search_.begin_found(q0, qd0, qdd0, target, T0);  // at rest then: the closed form holds
    } else {
      search_.begin(q0, qd0, qdd0, target, T0);
    }
    pending_steps_ = kReplanSteps;
    return ReferenceStatus::kOk;
  }

  // Advance by dt_s (>= 0) and return the reference there. The same cost every call,
  // plus at most kEvaluationsPerStep checks while a replan is searched.
  // time_scale in [0, 1] slows the motion (envelope protection): the path advances by
  // time_scale * dt_s and the returned qd, qdd are the rates along the slowed path
  // (qd * s, qdd * s^2; the s-dot term is left out, s changes slowly).
  // status: kReplanInfeasible on the step a replan is refused, kBadDt, else kOk.
  const ReferenceSample<S, N>& step(S dt_s, S time_scale = S(1), ReferenceStatus* status = nullptr) {
    ReferenceStatus st = ReferenceStatus::kOk;
    if (!is_finite(dt_s) || dt_s < S(0) || !is_finite(time_scale) || time_scale < S(0) ||
        time_scale > S(1)) {
      ++counters_.bad_dt;
      st = ReferenceStatus::kBadDt;
      dt_s = S(0);
      time_scale = S(0);
    }
    last_dt_s_ = dt_s;
    last_scale_ = time_scale;
    t_s_ = std::fmin(t_s_ + time_scale * dt_s, duration_s_);
    if (pending_steps_ > 0) {
      const ReplanSearchState found = search_.advance(limits_, kEvaluationsPerStep);
      if (--pending_steps_ == 0) {
        if (found == ReplanSearchState::kFound) {
          // The new move starts where the old one is now: at its start, unless the
          // scale changed while searching (then off by the path time that made).
          adopt(search_.start_q(), search_.start_qd(), search_.start_qdd(), search_.target(),
                search_.duration_s(), t_s_ - adopt_at_s_);
        } else {
          ++counters_.refused_infeasible;
          st = ReferenceStatus::kReplanInfeasible;
        }
        search_.cancel();
      }
    }
    const bool done = !(t_s_ < duration_s_);
    const S s2 = time_scale * time_scale;
    for (int i = 0; i < N; ++i) {
      const Quintic<S>& p = poly_[static_cast<unsigned>(i)];
      current_.q[i] = done ? target_[i] : p.pos(t_s_);
      path_qd_[i] = done ? S(0) : p.vel(t_s_);
      path_qdd_[i] = done ? S(0) : p.acc(t_s_);
      current_.qd[i] = time_scale * path_qd_[i];
      current_.qdd[i] = s2 * path_qdd_[i];
    }
    current_.arrived = done;
    if (status != nullptr) *status = st;
    return current_;
  }

  const ReferenceSample<S, N>& current() const { return current_; }
  const VecN<S, N>& target() const { return target_; }
  // A replan in motion is being searched: it takes effect in steps_to_replan() steps
  // (or is refused then); pending_target() and pending_duration_s() are its command.
  bool planning() const { return pending_steps_ > 0; }
  int steps_to_replan() const { return pending_steps_; }
  const VecN<S, N>& pending_target() const { return search_.target(); }
  S pending_duration_s() const { return pending_duration_s_; }
  // The path's rate before time scaling: the motion the operator asked for (the
  // envelope protection predicts the margin for this).
  const VecN<S, N>& path_qd() const { return path_qd_; }
  S duration_s() const { return duration_s_; }  // of the current move
  S elapsed_s() const { return t_s_; }
  const ReferenceCounters& counters() const { return counters_; }
  const ReferenceLimits<S, N>& limits() const { return limits_; }

 private:
  void hold_at(const VecN<S, N>& q) {
    for (int i = 0; i < N; ++i) poly_[static_cast<unsigned>(i)] = Quintic<S>::to_rest(q[i], S(0), S(0), q[i], S(1));
    t_s_ = S(0);
    duration_s_ = S(0);
  }

  // The move from (q0, qd0, qdd0) to target in T, entered at path time t0_s (0: its start).
  void adopt(const VecN<S, N>& q0, const VecN<S, N>& qd0, const VecN<S, N>& qdd0, const VecN<S, N>& target, S T,
             S t0_s) {
    ++counters_.moves_planned;
    target_ = target;
    if (!(T > S(0))) {  // already there and at rest: nothing to move
      current_.q = target;
      hold_at(target);
      current_.arrived = true;
      path_qd_.setZero();
      path_qdd_.setZero();
      return;
    }
    for (int i = 0; i < N; ++i) {
      poly_[static_cast<unsigned>(i)] = Quintic<S>::to_rest(q0[i], qd0[i], qdd0[i], target[i], T);
    }
    if (T > pending_duration_s_) ++counters_.duration_stretched;
    t_s_ = std::fmin(t0_s, T);
    duration_s_ = T;
    current_.arrived = false;
    path_qd_ = qd0;  // the new path starts at the reference's current rates
    path_qdd_ = qdd0;
  }

  ReferenceLimits<S, N> limits_{};
  ReferenceSample<S, N> current_{};
  VecN<S, N> target_ = VecN<S, N>::Zero();
  Quintic<S> poly_[N]{};
  VecN<S, N> path_qd_ = VecN<S, N>::Zero();   // rates along the path, before time scaling
  VecN<S, N> path_qdd_ = VecN<S, N>::Zero();
  S t_s_ = S(0);
  S duration_s_ = S(0);
  // The replan in motion being searched, and the last step's dt and scale it predicts with.
  Search search_{};
  int pending_steps_ = 0;
  S pending_duration_s_ = S(0);
  S adopt_at_s_ = S(0);  // path time of the current move at which the replan takes effect
  S last_dt_s_ = S(0);
  S last_scale_ = S(1);
  ReferenceCounters counters_{};
};

}  // namespace boomrt::control
