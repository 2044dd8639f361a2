#pragma once
// The stability-optimal shape of the boom for a bucket-tip target: the boom is
// redundant for the tip (with the platform held at a pitch, the telescope's extension
// and the turntable and elbow branches are free), so among the shapes that put the tip
// on the target the search picks the one the truck stands best under.
//
// A fixed list of candidates. First a scan: kExtensionSamples extensions evenly over
// the telescope's range (one without a telescope) on each of the four branches
// (turntable front/back, elbow up/down). Then, because the best shape usually sits
// where a joint reaches its limit, one slot per branch and end of its feasible run of
// scan samples: the boundary between the last infeasible and the first feasible
// sample is bisected kBisectSteps times and its feasible end is scored too.
// A candidate is feasible when the closed-form inverse reaches the target within the
// joint limits and the boom's centre line (every joint origin and the tip) keeps
// `clearance_m` above the ground the truck stands on. Each feasible candidate is
// scored as `boomrt loads` scores a pose: the boom held still there, the truck's
// quasi-static wheel loads on its (measured) slope, the minimum wheel-load ratio and
// the centre-of-pressure margin. The choice (docs/morphing.md):
//   - among the feasible candidates whose CoP margin is at least the envelope's
//     warning level, or among all feasible ones when none is, the largest minimum
//     wheel-load ratio (the normal reaction the paper manages by morphing), ties to
//     the larger CoP margin;
//   - the naive shape, for comparison, is what a tip controller without the search
//     gives: the feasible candidate closest to the present joint positions.
// Bounded cost: the search is a fixed sequence of units of work, steps_total() of them
// (at most kMaxSteps), and step(budget) does `budget` more, so it can be spread over
// ticks, step(1) a tick. A unit is one scan candidate (one closed-form inverse and
// forward kinematics, plus, when feasible, a static RNEA and the five-contact-set
// quasi-static solve), one bisection step of a boundary slot (one inverse and forward
// kinematics) or a boundary slot's final score (the RNEA and the quasi-static solve):
// no unit costs more than one scored candidate. The choice is kept up to date as each
// candidate is final, so the last unit adds only a few comparisons. No allocation.
#include <cstdint>
#include <limits>

#include "boomrt/dynamics/boom.hpp"
#include "boomrt/dynamics/tip_kinematics.hpp"
#include "boomrt/truck/assessment.hpp"
#include "boomrt/truck/boom_load_cases.hpp"

namespace boomrt {
namespace truck {

template <typename S>
struct TipShapeConfig {
  S platform_rad = S(0);         // platform pitch to hold (0: level)
  S clearance_m = S(0.30);       // lowest point of the boom's centre line above the ground
  S warning_margin_m = S(0.30);  // prefer CoP margins at least this (the envelope's warning)
};

// Why a target has no feasible shape (kOk: it has one).
enum class TipShapeVerdict : std::uint8_t {
  kOk = 0,
  kNotConfigured,   // the chain was refused, or begin() was not called
  kInvalidTarget,   // a non-finite target or gravity
  kBelowGround,     // the target is below the ground plane plus the clearance
  kOutOfReach,      // no extension and branch reaches it
  kJointLimit,      // reached only outside the joint limits
  kClearance,       // reached within the limits only with the boom too near the ground
};

const char* to_string(TipShapeVerdict v);

template <typename S, int N>
struct TipShape {
  VecN<S, N> q = VecN<S, N>::Zero();
  Vec3<S> tip_truck_m = Vec3<S>::Zero();  // where q puts the tip, truck axes
  S extension_m = S(0);
  TurntableBranch turntable = TurntableBranch::kFront;
  ElbowBranch elbow = ElbowBranch::kUp;
  TipSolveStatus solve = TipSolveStatus::kNotConfigured;
  bool feasible = false;          // reached, within limits, clear of the ground
  S clearance_m = S(0);           // lowest centre-line point above the ground
  S min_load_ratio = S(0);        // the truck under the boom held at q
  S cop_margin_m = S(0);
  bool tips_over = false;
};

// The choice's order: a larger minimum wheel-load ratio, ties to the larger CoP margin.
template <typename S, int N>
bool stands_better(const TipShape<S, N>& c, const TipShape<S, N>& than) {
  return c.min_load_ratio > than.min_load_ratio ||
         (c.min_load_ratio == than.min_load_ratio && c.cop_margin_m > than.cop_margin_m);
}

template <typename S, int N>
struct TipShapeResult {
  TipShapeVerdict verdict = TipShapeVerdict::kNotConfigured;
  int chosen = -1;  // candidate index of the stability-optimal shape, -1 when none
  int naive = -1;   // candidate index of the shape closest to the present joints
  bool chosen_meets_warning = false;
  int candidates = 0;
  int evaluated = 0;
  int feasible = 0;
};

template <typename S, int N, int kExtensionSamples = 49>
class StableTipShape {
  static_assert(kExtensionSamples >= 2, "at least the two ends of the telescope");

 public:
  static constexpr int kBranches = 4;
  static constexpr int kBisectSteps = 6;
  static constexpr int kBoundarySlots = kBranches * 2;
  static constexpr int kMaxCandidates = kExtensionSamples * kBranches + kBoundarySlots;
  // A boundary slot's units: its kBisectSteps bisection steps, then its score.
  static constexpr int kStepsPerSlot = kBisectSteps + 1;
  // The units of a search with a telescope (the most): step(1) calls until done().
  static constexpr int kMaxSteps = kExtensionSamples * kBranches + kBoundarySlots * kStepsPerSlot;

  // The boom (with the payload it carries, e.g. the estimated one), the truck and the
  // search's constants. The boom and truck must outlive the search.
  TipChainError configure(const Model<S, N>& boom, const TruckModel<S>& truck,
                          const StabilityThresholds<S>& thresholds, const TipShapeConfig<S>& config);

  // Starts a search for the tip at `tip_truck_m` (truck axes: ISO 8855, origin at the
  // sprung CG) with gravity `gravity_truck_mps2` in truck axes (the slope, measured)
  // and the boom at `q_now`. Refuses at once what needs no evaluation (kInvalidTarget,
  // kBelowGround, kNotConfigured); otherwise kOk and step() does the rest.
  TipShapeVerdict begin(const Vec3<S>& tip_truck_m, const Vec3<S>& gravity_truck_mps2, const VecN<S, N>& q_now);

  // Does up to `budget` more units of work; true once all are done and the result is
  // final (at once after a refused begin()).
  bool step(int budget);
  bool done() const { return next_ >= steps_; }
  // The units of a search begun with kOk on this chain, whatever the target: done()
  // after exactly this many step(1) calls (ceil(steps_total() / b) calls of step(b)).
  // kMaxSteps with a telescope, kBranches without one (a scan of one sample); 0 on a
  // refused chain.
  int steps_total() const {
    if (boom_ == nullptr || chain_.error() != TipChainError::kOk) return 0;
    return chain_.has_free_joint() ? kMaxSteps : samples_ * kBranches;
  }

  // The whole search at once (tools and tests).
  const TipShapeResult<S, N>& solve(const Vec3<S>& tip_truck_m, const Vec3<S>& gravity_truck_mps2,
                                    const VecN<S, N>& q_now) {
    if (begin(tip_truck_m, gravity_truck_mps2, q_now) == TipShapeVerdict::kOk) (void)step(steps_);
    return result_;
  }

  // What a path planner asks of a joint vector q, by the search's own computations
  // (after configure(); at any time, also between a search's steps, which they do not
  // disturb):
  //   - clearance_of: the lowest point of the boom's centre line (every joint origin
  //     and the tip) above the ground the truck stands on [m]; the overload with
  //     tip_truck_m also gives the tip's position in truck axes (the same forward
  //     kinematics);
  //   - clears_ground: whether that is at least config().clearance_m;
  //   - score_pose: the boom held still at q, the truck's quasi-static wheel loads with
  //     the gravity of the last begin(): writes out.min_load_ratio, out.cop_margin_m
  //     and out.tips_over, nothing else.
  // No allocation: they share the search's workspace. clearance_of is NaN (and
  // clears_ground false) before configure().
  S clearance_of(const VecN<S, N>& q) const {
    Vec3<S> tip;
    return centre_line_clearance(q, tip);
  }
  S clearance_of(const VecN<S, N>& q, Vec3<S>& tip_truck_m) const { return centre_line_clearance(q, tip_truck_m); }
  bool clears_ground(const VecN<S, N>& q) const { return clearance_of(q) >= config_.clearance_m; }
  void score_pose(const VecN<S, N>& q, TipShape<S, N>& out) const;

  const TipShapeConfig<S>& config() const { return config_; }
  // The last begin()'s target and gravity (truck axes), zero before the first.
  const Vec3<S>& target() const { return target_truck_m_; }
  const Vec3<S>& gravity() const { return gravity_truck_; }

  const TipShapeResult<S, N>& result() const { return result_; }
  const TipShape<S, N>& candidate(int k) const { return shapes_[static_cast<std::size_t>(k)]; }
  // The chosen and the naive shape: meaningful when result().verdict is kOk (and the
  // search done); otherwise the first candidate, not feasible.
  const TipShape<S, N>& chosen() const { return candidate(result_.chosen < 0 ? 0 : result_.chosen); }
  const TipShape<S, N>& naive() const { return candidate(result_.naive < 0 ? 0 : result_.naive); }
  const TipChain<S, N>& chain() const { return chain_; }
  S ground_z_truck_m() const { return ground_z_m_; }
  // Points the search at another copy of its boom (a copied owner's own): same
  // chain, state kept.
  void rebind(const Model<S, N>& boom) {
    boom_ = &boom;
    chain_.rebind(boom);
  }

 private:
  void run_unit(int u);
  void evaluate_sample(int k);
  void open_boundary(int slot);
  void bisect_boundary(int slot);
  void close_boundary(int slot);
  bool reach(TipShape<S, N>& c);  // solve and check clearance: true when feasible
  void score(TipShape<S, N>& c);  // a feasible candidate: score_pose and count it
  void fold(int k);               // candidate k is final: into the running choice
  void finish();
  S centre_line_clearance(const VecN<S, N>& q, Vec3<S>& tip_truck_m) const;

  const Model<S, N>* boom_ = nullptr;
  const TruckModel<S>* truck_ = nullptr;
  StabilityThresholds<S> thresholds_{};
  TipShapeConfig<S> config_{};
  TipChain<S, N> chain_{};
  // The forward kinematics and RNEA workspace. Nothing in it outlives one unit of work
  // or one call of the public queries, so the const queries may use it too.
  mutable Data<S, N> data_{};
  S ground_z_m_ = S(0);  // the ground plane in truck axes (the contact patches' height)

  Vec3<S> target_truck_m_ = Vec3<S>::Zero();
  Vec3<S> target0_m_ = Vec3<S>::Zero();  // the target in frame 0
  Vec3<S> gravity_truck_ = Vec3<S>::Zero();
  VecN<S, N> q_now_ = VecN<S, N>::Zero();
  int samples_ = 1;
  int scan_ = 0;  // scan candidates: samples_ x kBranches
  int candidates_ = 0;
  int steps_ = 0;  // units of this search (0 after a refusal)
  int next_ = 0;   // the next unit
  std::array<TipShape<S, N>, kMaxCandidates> shapes_{};
  TipShapeResult<S, N> result_{};

  // The boundary slot being bisected (between its units).
  bool slot_open_ = false;
  S slot_in_m_ = S(0), slot_out_m_ = S(0);  // the feasible and infeasible ends
  S slot_start_m_ = S(0);                   // the scan sample's extension it started from
  TipShape<S, N> probe_{};

  // The running choice over the final candidates, in index order (finish() reads it).
  bool any_solved_ = false, any_inside_ = false, warned_exists_ = false;
  int best_warned_ = -1, best_any_ = -1, nearest_ = -1;
  S nearest_distance_ = S(0);
};

}  // namespace truck
}  // namespace boomrt

#include "boomrt/truck/stable_tip_shape_impl.hpp"
