#pragma once
// The search for a replan's duration, in bounded increments: a new set point in
// motion checks the candidates T_k = T_0 * growth^k (k < kCandidates) in turn, each
// joint's quintic from the start state against its limits (reference_generator.hpp
// says how), and the first candidate every joint keeps wins. One evaluation is one
// (candidate, joint) pair: a quintic and its exact extremes, a few thousand
// instructions. advance(n) does at most n of them, so a tick can take a fixed share
// and the whole search ends after at most kCandidates * N evaluations. The order,
// and so the result, is that of the search done at once (search_at_once()).
#include <cmath>

#include "boomrt/control/reference_limits.hpp"
#include "boomrt/control/quintic.hpp"
#include "boomrt/dynamics/types.hpp"

namespace boomrt::control {

// Where a search stands.
enum class ReplanSearchState : unsigned char { kIdle, kSearching, kFound, kInfeasible };

// The first duration worth checking from (q0, qd0) to target: the rest-to-rest bound
// for each joint's distance (exact from rest, with a tiny slack for rounding in the
// closed-form peaks); in motion at least the time to stop at half the acceleration limit.
template <typename S, int N>
S first_replan_candidate(const ReferenceLimits<S, N>& limits, const VecN<S, N>& q0, const VecN<S, N>& qd0,
                         const VecN<S, N>& target, S duration_s, bool at_rest) {
  S T_limits = S(0);
  for (int i = 0; i < N; ++i) {
    const S D = std::fabs(target[i] - q0[i]);
    T_limits = std::fmax(T_limits, S(15.0 / 8.0) * D / limits.qd_max[i]);
    T_limits = std::fmax(T_limits, std::sqrt(S(5.773502691896258) * D / limits.qdd_max[i]));
  }
  S T0 = std::fmax(duration_s, T_limits * S(1.0000001));
  if (!at_rest) {
    for (int i = 0; i < N; ++i) T0 = std::fmax(T0, S(2) * std::fabs(qd0[i]) / limits.qdd_max[i]);
    T0 = std::fmax(T0, S(1e-3));
  }
  return T0;
}

template <typename S, int N>
class ReplanSearch {
 public:
  static constexpr int kCandidates = 12;
  static constexpr double kGrowth = 1.25;  // 1.25^11 = 11.6: up to 11.6x the first candidate
  static constexpr int kMaxEvaluations = kCandidates * N;

  // A search from (q0, qd0, qdd0) to `target`, the first candidate T0 > 0.
  void begin(const VecN<S, N>& q0, const VecN<S, N>& qd0, const VecN<S, N>& qdd0, const VecN<S, N>& target,
             S T0) {
    q0_ = q0;
    qd0_ = qd0;
    qdd0_ = qdd0;
    target_ = target;
    T0_ = T0;
    Tk_ = T0;
    growth_ = S(1);
    candidate_ = 0;
    joint_ = 0;
    evaluations_ = 0;
    state_ = ReplanSearchState::kSearching;
  }

  // A start at rest: the rest-to-rest bound T0 is exact, nothing to search.
  void begin_found(const VecN<S, N>& q0, const VecN<S, N>& qd0, const VecN<S, N>& qdd0, const VecN<S, N>& target,
                   S T0) {
    begin(q0, qd0, qdd0, target, T0);
    state_ = ReplanSearchState::kFound;
  }

  void cancel() { state_ = ReplanSearchState::kIdle; }

  // At most max_evaluations more (candidate, joint) checks; returns the state after.
  ReplanSearchState advance(const ReferenceLimits<S, N>& limits, int max_evaluations) {
    for (int n = 0; n < max_evaluations && state_ == ReplanSearchState::kSearching; ++n) {
      if (joint_ == 0) {  // a new candidate: the same arithmetic as T0 * 1.25^k done at once
        Tk_ = T0_ * growth_;
        growth_ *= S(kGrowth);
      }
      ++evaluations_;
      if (joint_keeps_limits(limits, joint_, Tk_)) {
        if (++joint_ == N) state_ = ReplanSearchState::kFound;
      } else {
        joint_ = 0;
        if (++candidate_ == kCandidates) state_ = ReplanSearchState::kInfeasible;
      }
    }
    return state_;
  }

  ReplanSearchState state() const { return state_; }
  int evaluations() const { return evaluations_; }  // (candidate, joint) checks since begin()
  S duration_s() const { return Tk_; }  // the winning candidate (kFound)
  const VecN<S, N>& start_q() const { return q0_; }
  const VecN<S, N>& start_qd() const { return qd0_; }
  const VecN<S, N>& start_qdd() const { return qdd0_; }
  const VecN<S, N>& target() const { return target_; }

 private:
  bool joint_keeps_limits(const ReferenceLimits<S, N>& limits, int i, S T) const {
    const Quintic<S> plan = Quintic<S>::to_rest(q0_[i], qd0_[i], qdd0_[i], target_[i], T);
    const QuinticExtremes<S> e = extremes(plan, T);
    const S tol = S(1e-6);
    return e.qd_abs_max <= limits.qd_max[i] * (S(1) + tol) && e.qdd_abs_max <= limits.qdd_max[i] * (S(1) + tol) &&
           e.q_min >= limits.q_min[i] - tol * (S(1) + std::fabs(limits.q_min[i])) &&
           e.q_max <= limits.q_max[i] + tol * (S(1) + std::fabs(limits.q_max[i]));
  }

  VecN<S, N> q0_ = VecN<S, N>::Zero();
  VecN<S, N> qd0_ = VecN<S, N>::Zero();
  VecN<S, N> qdd0_ = VecN<S, N>::Zero();
  VecN<S, N> target_ = VecN<S, N>::Zero();
  S T0_ = S(0);
  S Tk_ = S(0);
  S growth_ = S(1);
  int candidate_ = 0;
  int joint_ = 0;
  int evaluations_ = 0;
  ReplanSearchState state_ = ReplanSearchState::kIdle;
};

// The same search without a bound per call: kFound (duration in T_s) or kInfeasible.
template <typename S, int N>
ReplanSearchState search_at_once(const ReferenceLimits<S, N>& limits, const VecN<S, N>& q0, const VecN<S, N>& qd0,
                                 const VecN<S, N>& qdd0, const VecN<S, N>& target, S T0, S& T_s) {
  ReplanSearch<S, N> search;
  search.begin(q0, qd0, qdd0, target, T0);
  const ReplanSearchState st = search.advance(limits, ReplanSearch<S, N>::kMaxEvaluations);
  T_s = search.duration_s();
  return st;
}

}  // namespace boomrt::control
