#pragma once
// Tip-space kinematics of a boom: where the bucket tip (the tool frame's origin) is and
// how the platform is pitched, and the inverse: the joint positions that put the tip at
// a target with the platform at a given pitch.
//
// The chains it solves: a turntable (revolute about the vertical z0, no offset off the
// axis), then a lower-boom revolute whose axis is horizontal (alpha = +pi/2, no lateral
// offset), then joints with alpha = 0 and no lateral offset (d = 0, prismatic axes in
// the plane): all of them move the tip in the boom's vertical plane. Exactly three of
// the planar joints are revolute (lower boom, upper boom, bucket); at most one is
// prismatic (the telescope), whose extension is the family's free parameter. The
// default 5-joint boom and the paper's 4-joint boom (no telescope: a finite set of
// solutions) are such chains. docs/morphing.md derives the solution.
//
// Allocation-free, fixed cost: one inverse solution is a closed form.
#include <cmath>
#include <cstdint>

#include "boomrt/dynamics/data.hpp"
#include "boomrt/dynamics/kinematics.hpp"
#include "boomrt/dynamics/model.hpp"

namespace boomrt {

// The platform's pitch: the angle of the tool frame's x axis above the horizontal,
// measured in the boom's vertical plane from the turntable's heading [rad]. 0 is a
// level platform facing out along the boom.
template <typename S>
struct TipPose {
  Vec3<S> p0_m = Vec3<S>::Zero();  // the tool frame's origin in frame 0
  S platform_rad = S(0);
};

template <typename S, int N>
TipPose<S> tip_pose(const Model<S, N>& model, Data<S, N>& data, const VecN<S, N>& q) {
  forward_kinematics(model, data, q);
  TipPose<S> t;
  t.p0_m = data.p0_tool_m;
  const S heading = model.theta_rad[0] + q[0];
  const Vec3<S> x = data.R0_tool.col(0);
  t.platform_rad = std::atan2(x.z(), x.x() * std::cos(heading) + x.y() * std::sin(heading));
  return t;
}

enum class TipChainError : std::uint8_t {
  kOk = 0,
  kTooFewJoints,       // fewer than four joints
  kNoTurntable,        // joint 1 is not a revolute about the vertical through the origin
  kNoLowerBoom,        // joint 2 is not a revolute with a horizontal axis (alpha = +pi/2), no lateral offset
  kNotPlanar,          // a later joint leaves the boom's plane (alpha != 0, d != 0, axis or tool off the plane)
  kNotThreeRevolutes,  // the plane needs exactly three revolute joints
  kTwoPrismatic,       // more than one prismatic joint
};

const char* to_string(TipChainError e);

// Which of the solutions for one free parameter: the turntable facing the target
// (front) or turned half a turn with the boom reaching back over it (back), and the
// upper boom's elbow above (up) or below (down) the line from the lower-boom pivot to
// the bucket pivot.
enum class TurntableBranch : std::uint8_t { kFront = 0, kBack = 1 };
enum class ElbowBranch : std::uint8_t { kUp = 0, kDown = 1 };

enum class TipSolveStatus : std::uint8_t {
  kOk = 0,
  kNotConfigured,   // the chain was refused (TipChain::error)
  kUnreachable,     // no elbow reaches the target with this free parameter
  kOutsideLimits,   // reached, but a joint is outside its limits
  kFreeOutsideLimits,  // the free parameter is outside the telescope's limits
};

// The chain's constants for the inverse, from the model, once.
template <typename S, int N>
class TipChain {
 public:
  TipChainError configure(const Model<S, N>& model);
  // Points the chain at another copy of the same boom (a copied owner's own): the
  // geometry taken at configure() stands.
  void rebind(const Model<S, N>& model) { model_ = &model; }
  TipChainError error() const { return error_; }
  bool has_free_joint() const { return prismatic_ >= 0; }
  int free_joint() const { return prismatic_; }  // the telescope's index, -1 without one
  S free_min() const { return free_min_; }
  S free_max() const { return free_max_; }

  // The joint positions that put the tool's origin at `target_p0_m` (frame 0) with the
  // platform at `platform_rad`, for the telescope at `free` (ignored without one), on
  // the given branches. Revolute joints are brought within their limits by whole turns
  // where they can be. q is written in every case but kNotConfigured.
  TipSolveStatus solve(const Vec3<S>& target_p0_m, S platform_rad, S free, TurntableBranch turntable,
                       ElbowBranch elbow, VecN<S, N>& q) const;

 private:
  struct Planar {
    S x = S(0), y = S(0);
  };
  // The vector from the pivot of revolute `from` to the origin of frame `to` (or the
  // tool, to = N) in the rotation of `from`'s frame, and the fixed angles on the way.
  Planar offset_between(int from, int to, S free, S& fixed_angle) const;
  bool within_limits_by_turns(int i, S& qi) const;

  const Model<S, N>* model_ = nullptr;
  TipChainError error_ = TipChainError::kTooFewJoints;
  int revolute_[3] = {-1, -1, -1};
  int prismatic_ = -1;
  S free_min_ = S(0), free_max_ = S(0);
  S pedestal_height_m_ = S(0);
  S tool_angle_rad_ = S(0);  // the tool x axis's angle in the last frame's plane
};

}  // namespace boomrt

#include "boomrt/dynamics/tip_kinematics_impl.hpp"
