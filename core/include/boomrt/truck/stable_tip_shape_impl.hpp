#pragma once
// Template definitions of StableTipShape (stable_tip_shape.hpp).
#include <cmath>
#include <limits>

#include "boomrt/truck/stable_tip_shape.hpp"

namespace boomrt {
namespace truck {

inline const char* to_string(TipShapeVerdict v) {
  switch (v) {
    case TipShapeVerdict::kOk: return "ok";
    case TipShapeVerdict::kNotConfigured: return "the boom's chain has no tip-space inverse";
    case TipShapeVerdict::kInvalidTarget: return "the target or gravity is not finite";
    case TipShapeVerdict::kBelowGround: return "below the ground plane (less the clearance)";
    case TipShapeVerdict::kOutOfReach: return "out of reach";
    case TipShapeVerdict::kJointLimit: return "reachable only outside the joint limits";
    case TipShapeVerdict::kClearance: return "reachable only with the boom too near the ground";
  }
  return "unknown tip-shape verdict";
}

template <typename S, int N, int K>
TipChainError StableTipShape<S, N, K>::configure(const Model<S, N>& boom, const TruckModel<S>& truck,
                                                 const StabilityThresholds<S>& thresholds,
                                                 const TipShapeConfig<S>& config) {
  boom_ = &boom;
  truck_ = &truck;
  thresholds_ = thresholds;
  config_ = config;
  ground_z_m_ = -truck.cg_height_m;
  const TipChainError e = chain_.configure(boom);
  samples_ = chain_.has_free_joint() ? K : 1;
  scan_ = samples_ * kBranches;
  candidates_ = 0;
  steps_ = 0;
  next_ = 0;
  result_ = TipShapeResult<S, N>{};
  return e;
}

template <typename S, int N, int K>
TipShapeVerdict StableTipShape<S, N, K>::begin(const Vec3<S>& tip_truck_m, const Vec3<S>& gravity_truck_mps2,
                                               const VecN<S, N>& q_now) {
  result_ = TipShapeResult<S, N>{};
  candidates_ = 0;
  steps_ = 0;
  next_ = 0;
  if (boom_ == nullptr || chain_.error() != TipChainError::kOk) return result_.verdict;
  target_truck_m_ = tip_truck_m;
  gravity_truck_ = gravity_truck_mps2;
  const bool finite = tip_truck_m.allFinite() && gravity_truck_mps2.allFinite() && q_now.allFinite();
  if (!finite) {
    result_.verdict = TipShapeVerdict::kInvalidTarget;
    return result_.verdict;
  }
  if (!(tip_truck_m.z() >= ground_z_m_ + config_.clearance_m)) {
    result_.verdict = TipShapeVerdict::kBelowGround;
    return result_.verdict;
  }
  target0_m_ = boom_->R_mount.transpose() * (tip_truck_m - boom_->mount_position_m);
  q_now_ = q_now;
  candidates_ = scan_ + (chain_.has_free_joint() ? kBoundarySlots : 0);
  steps_ = steps_total();
  result_.candidates = candidates_;
  slot_open_ = false;
  any_solved_ = any_inside_ = warned_exists_ = false;
  best_warned_ = best_any_ = nearest_ = -1;
  nearest_distance_ = std::numeric_limits<S>::infinity();
  result_.verdict = TipShapeVerdict::kOk;  // provisional: final once every unit is done
  return result_.verdict;
}

template <typename S, int N, int K>
bool StableTipShape<S, N, K>::step(int budget) {
  if (done()) return true;
  for (int b = 0; b < budget && next_ < steps_; ++b) run_unit(next_++);
  if (done()) finish();
  return done();
}

// Units 0 .. scan_ - 1: the scan candidates; then kStepsPerSlot a boundary slot, in
// slot order: its bisection steps, then its score.
template <typename S, int N, int K>
void StableTipShape<S, N, K>::run_unit(int u) {
  if (u < scan_) {
    evaluate_sample(u);
    return;
  }
  const int slot = (u - scan_) / kStepsPerSlot;
  const int phase = (u - scan_) % kStepsPerSlot;
  if (phase == 0) open_boundary(slot);
  if (phase < kBisectSteps) {
    bisect_boundary(slot);
  } else {
    close_boundary(slot);
  }
}

template <typename S, int N, int K>
S StableTipShape<S, N, K>::centre_line_clearance(const VecN<S, N>& q, Vec3<S>& tip_truck_m) const {
  if (boom_ == nullptr) return std::numeric_limits<S>::quiet_NaN();
  // The centre line is straight between joint origins: its lowest point is one of them.
  forward_kinematics(*boom_, data_, q);
  tip_truck_m = boom_->mount_position_m + boom_->R_mount * data_.p0_tool_m;
  S lowest = tip_truck_m.z();
  for (int i = 0; i < N; ++i) {
    lowest = std::fmin(lowest, boom_->mount_position_m.z() + data_.p0_m[static_cast<std::size_t>(i)].z());
  }
  return lowest - ground_z_m_;
}

template <typename S, int N, int K>
bool StableTipShape<S, N, K>::reach(TipShape<S, N>& c) {
  c.solve = chain_.solve(target0_m_, config_.platform_rad, c.extension_m, c.turntable, c.elbow, c.q);
  c.feasible = false;
  if (c.solve != TipSolveStatus::kOk) return false;
  c.clearance_m = centre_line_clearance(c.q, c.tip_truck_m);
  c.feasible = c.clearance_m >= config_.clearance_m;
  return c.feasible;
}

template <typename S, int N, int K>
void StableTipShape<S, N, K>::score_pose(const VecN<S, N>& q, TipShape<S, N>& out) const {
  TruckInputs<S> in;
  in.cg_wrench = held_boom_cg_wrench(*boom_, data_, q, gravity_truck_);
  in.gravity_mps2 = gravity_truck_;
  const TruckAssessment<S> a = assess_truck(*truck_, in, thresholds_);
  out.min_load_ratio = a.stability.min_load_ratio;
  out.cop_margin_m = a.stability.cop_margin_m;
  out.tips_over = a.stability.tip_over;
}

template <typename S, int N, int K>
void StableTipShape<S, N, K>::score(TipShape<S, N>& c) {
  ++result_.feasible;
  score_pose(c.q, c);
}

template <typename S, int N, int K>
void StableTipShape<S, N, K>::evaluate_sample(int k) {
  TipShape<S, N>& c = shapes_[static_cast<std::size_t>(k)];
  c = TipShape<S, N>{};
  const int sample = k / kBranches;
  c.turntable = (k & 1) != 0 ? TurntableBranch::kBack : TurntableBranch::kFront;
  c.elbow = (k & 2) != 0 ? ElbowBranch::kDown : ElbowBranch::kUp;
  c.extension_m = samples_ > 1 ? chain_.free_min() + (chain_.free_max() - chain_.free_min()) * S(sample) / S(samples_ - 1)
                               : S(0);
  if (reach(c)) score(c);
  fold(k);
}

// Slot 2b: branch b's first feasible scan sample, bisected towards the infeasible one
// before it; slot 2b + 1: its last, towards the one after it. A slot without such a
// boundary (no feasible sample, or the run reaches the end of the range) stays empty.
// Its first unit finds the boundary (and bisects once), each unit one bisection step,
// the last scores the feasible end.
template <typename S, int N, int K>
void StableTipShape<S, N, K>::open_boundary(int slot) {
  TipShape<S, N>& c = shapes_[static_cast<std::size_t>(scan_ + slot)];
  c = TipShape<S, N>{};
  slot_open_ = false;
  const int branch = slot / 2;
  const bool lower_end = (slot & 1) == 0;
  int first = -1, last = -1;
  for (int i = 0; i < samples_; ++i) {
    if (!shapes_[static_cast<std::size_t>(i * kBranches + branch)].feasible) continue;
    first = first < 0 ? i : first;
    last = i;
  }
  const int inside = lower_end ? first : last;
  const int outside = lower_end ? first - 1 : last + 1;
  if (inside < 0 || outside < 0 || outside >= samples_) return;
  c = shapes_[static_cast<std::size_t>(inside * kBranches + branch)];
  slot_in_m_ = c.extension_m;
  slot_start_m_ = c.extension_m;
  slot_out_m_ = shapes_[static_cast<std::size_t>(outside * kBranches + branch)].extension_m;
  probe_ = c;
  slot_open_ = true;
}

template <typename S, int N, int K>
void StableTipShape<S, N, K>::bisect_boundary(int slot) {
  if (!slot_open_) return;
  probe_.extension_m = S(0.5) * (slot_in_m_ + slot_out_m_);
  if (reach(probe_)) {
    slot_in_m_ = probe_.extension_m;
    shapes_[static_cast<std::size_t>(scan_ + slot)] = probe_;
  } else {
    slot_out_m_ = probe_.extension_m;
  }
}

template <typename S, int N, int K>
void StableTipShape<S, N, K>::close_boundary(int slot) {
  const int k = scan_ + slot;
  TipShape<S, N>& c = shapes_[static_cast<std::size_t>(k)];
  if (slot_open_) {
    if (c.extension_m == slot_start_m_) {
      c = TipShape<S, N>{};  // no step got closer: the scan sample itself is already scored
    } else {
      score(c);
    }
  }
  slot_open_ = false;
  fold(k);
}

// Candidate k is final (they are, in index order): the counts of finish() and the
// choice's rule applied one candidate at a time, the stability-optimal shape kept both
// among the candidates that meet the warning level and among all feasible ones.
template <typename S, int N, int K>
void StableTipShape<S, N, K>::fold(int k) {
  ++result_.evaluated;
  const TipShape<S, N>& c = shapes_[static_cast<std::size_t>(k)];
  any_solved_ = any_solved_ || c.solve == TipSolveStatus::kOk || c.solve == TipSolveStatus::kOutsideLimits;
  any_inside_ = any_inside_ || c.solve == TipSolveStatus::kOk;
  if (!c.feasible) return;
  const S distance = (c.q - q_now_).squaredNorm();
  if (distance < nearest_distance_) {
    nearest_distance_ = distance;
    nearest_ = k;
  }
  const auto better_than = [&](int best) {
    return best < 0 || stands_better(c, shapes_[static_cast<std::size_t>(best)]);
  };
  if (better_than(best_any_)) best_any_ = k;
  if (c.cop_margin_m >= config_.warning_margin_m) {
    warned_exists_ = true;
    if (better_than(best_warned_)) best_warned_ = k;
  }
}

template <typename S, int N, int K>
void StableTipShape<S, N, K>::finish() {
  if (result_.feasible == 0) {
    result_.verdict = !any_solved_   ? TipShapeVerdict::kOutOfReach
                      : !any_inside_ ? TipShapeVerdict::kJointLimit
                                     : TipShapeVerdict::kClearance;
    return;
  }
  result_.naive = nearest_;
  result_.chosen = warned_exists_ ? best_warned_ : best_any_;
  result_.chosen_meets_warning = warned_exists_;
  result_.verdict = TipShapeVerdict::kOk;
}

}  // namespace truck
}  // namespace boomrt
