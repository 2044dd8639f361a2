#pragma once
// Template definitions of StableTipShape (stable_tip_shape.hpp).
#include <cmath>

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
  next_ = 0;
  result_ = TipShapeResult<S, N>{};
  return e;
}

template <typename S, int N, int K>
TipShapeVerdict StableTipShape<S, N, K>::begin(const Vec3<S>& tip_truck_m, const Vec3<S>& gravity_truck_mps2,
                                               const VecN<S, N>& q_now) {
  result_ = TipShapeResult<S, N>{};
  candidates_ = 0;
  next_ = 0;
  if (boom_ == nullptr || chain_.error() != TipChainError::kOk) return result_.verdict;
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
  gravity_truck_ = gravity_truck_mps2;
  q_now_ = q_now;
  candidates_ = scan_ + (chain_.has_free_joint() ? kBoundarySlots : 0);
  result_.candidates = candidates_;
  result_.verdict = TipShapeVerdict::kOk;  // provisional: final once every candidate is in
  return result_.verdict;
}

template <typename S, int N, int K>
bool StableTipShape<S, N, K>::step(int budget) {
  if (done()) return true;
  for (int b = 0; b < budget && next_ < candidates_; ++b) evaluate(next_++);
  if (done()) finish();
  return done();
}

template <typename S, int N, int K>
bool StableTipShape<S, N, K>::reach(TipShape<S, N>& c) {
  c.solve = chain_.solve(target0_m_, config_.platform_rad, c.extension_m, c.turntable, c.elbow, c.q);
  c.feasible = false;
  if (c.solve != TipSolveStatus::kOk) return false;
  // The centre line is straight between joint origins: its lowest point is one of them.
  const TipPose<S> pose = tip_pose(*boom_, data_, c.q);
  c.tip_truck_m = boom_->mount_position_m + boom_->R_mount * pose.p0_m;
  S lowest = c.tip_truck_m.z();
  for (int i = 0; i < N; ++i) {
    lowest = std::fmin(lowest, boom_->mount_position_m.z() + data_.p0_m[static_cast<std::size_t>(i)].z());
  }
  c.clearance_m = lowest - ground_z_m_;
  c.feasible = c.clearance_m >= config_.clearance_m;
  return c.feasible;
}

template <typename S, int N, int K>
void StableTipShape<S, N, K>::score(TipShape<S, N>& c) {
  ++result_.feasible;
  TruckInputs<S> in;
  in.cg_wrench = held_boom_cg_wrench(*boom_, data_, c.q, gravity_truck_);
  in.gravity_mps2 = gravity_truck_;
  const TruckAssessment<S> a = assess_truck(*truck_, in, thresholds_);
  c.min_load_ratio = a.stability.min_load_ratio;
  c.cop_margin_m = a.stability.cop_margin_m;
  c.tips_over = a.stability.tip_over;
}

template <typename S, int N, int K>
void StableTipShape<S, N, K>::evaluate(int k) {
  ++result_.evaluated;
  if (k >= scan_) {
    refine_boundary(k - scan_);
    return;
  }
  TipShape<S, N>& c = shapes_[static_cast<std::size_t>(k)];
  c = TipShape<S, N>{};
  const int sample = k / kBranches;
  c.turntable = (k & 1) != 0 ? TurntableBranch::kBack : TurntableBranch::kFront;
  c.elbow = (k & 2) != 0 ? ElbowBranch::kDown : ElbowBranch::kUp;
  c.extension_m = samples_ > 1 ? chain_.free_min() + (chain_.free_max() - chain_.free_min()) * S(sample) / S(samples_ - 1)
                               : S(0);
  if (reach(c)) score(c);
}

// Slot 2b: branch b's first feasible scan sample, bisected towards the infeasible one
// before it; slot 2b + 1: its last, towards the one after it. A slot without such a
// boundary (no feasible sample, or the run reaches the end of the range) stays empty.
template <typename S, int N, int K>
void StableTipShape<S, N, K>::refine_boundary(int slot) {
  TipShape<S, N>& c = shapes_[static_cast<std::size_t>(scan_ + slot)];
  c = TipShape<S, N>{};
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
  S s_in = c.extension_m;
  S s_out = shapes_[static_cast<std::size_t>(outside * kBranches + branch)].extension_m;
  TipShape<S, N> probe = c;
  for (int b = 0; b < kBisectSteps; ++b) {
    probe.extension_m = S(0.5) * (s_in + s_out);
    if (reach(probe)) {
      s_in = probe.extension_m;
      c = probe;
    } else {
      s_out = probe.extension_m;
    }
  }
  if (c.extension_m == shapes_[static_cast<std::size_t>(inside * kBranches + branch)].extension_m) {
    c = TipShape<S, N>{};  // no step got closer: the scan sample itself is already scored
    return;
  }
  score(c);
}

template <typename S, int N, int K>
void StableTipShape<S, N, K>::finish() {
  bool any_solved = false, any_inside = false;
  for (int k = 0; k < candidates_; ++k) {
    const TipShape<S, N>& c = shapes_[static_cast<std::size_t>(k)];
    any_solved = any_solved || c.solve == TipSolveStatus::kOk || c.solve == TipSolveStatus::kOutsideLimits;
    any_inside = any_inside || c.solve == TipSolveStatus::kOk;
  }
  if (result_.feasible == 0) {
    result_.verdict = !any_solved   ? TipShapeVerdict::kOutOfReach
                      : !any_inside ? TipShapeVerdict::kJointLimit
                                    : TipShapeVerdict::kClearance;
    return;
  }
  bool warned_exists = false;
  for (int k = 0; k < candidates_; ++k) {
    const TipShape<S, N>& c = shapes_[static_cast<std::size_t>(k)];
    warned_exists = warned_exists || (c.feasible && c.cop_margin_m >= config_.warning_margin_m);
  }
  S best_distance = std::numeric_limits<S>::infinity();
  for (int k = 0; k < candidates_; ++k) {
    const TipShape<S, N>& c = shapes_[static_cast<std::size_t>(k)];
    if (!c.feasible) continue;
    const S distance = (c.q - q_now_).squaredNorm();
    if (distance < best_distance) {
      best_distance = distance;
      result_.naive = k;
    }
    if (warned_exists && !(c.cop_margin_m >= config_.warning_margin_m)) continue;
    const TipShape<S, N>* best = result_.chosen >= 0 ? &shapes_[static_cast<std::size_t>(result_.chosen)] : nullptr;
    const bool better = best == nullptr || c.min_load_ratio > best->min_load_ratio ||
                        (c.min_load_ratio == best->min_load_ratio && c.cop_margin_m > best->cop_margin_m);
    if (better) result_.chosen = k;
  }
  result_.chosen_meets_warning = warned_exists;
  result_.verdict = TipShapeVerdict::kOk;
}

}  // namespace truck
}  // namespace boomrt
