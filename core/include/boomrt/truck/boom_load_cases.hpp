#pragma once
// The truck under the boom of core/: the held boom's CG wrench for a pose and a
// gravity direction, and the ANSI A92.2-style stability check over a grid of boom
// poses (1.5x rated platform load on level ground; 1.33x on a 5-degree slope in
// every direction). Streams the cases: nothing is stored, nothing allocated.
#include <array>
#include <cmath>
#include <cstddef>

#include "boomrt/dynamics/base_motion.hpp"
#include "boomrt/dynamics/base_wrench.hpp"
#include "boomrt/dynamics/data.hpp"
#include "boomrt/dynamics/model.hpp"
#include "boomrt/dynamics/rnea.hpp"
#include "boomrt/truck/assessment.hpp"

namespace boomrt {
namespace truck {

// The wrench a boom held still at q puts on the truck (about the sprung CG, truck
// axes) with gravity given in truck axes (gravity_in_truck / gravity_on_slope).
template <typename S, int N>
Wrench<S> held_boom_cg_wrench(const Model<S, N>& boom, Data<S, N>& data, const VecN<S, N>& q,
                              const Vec3<S>& gravity_truck_mps2) {
  BaseMotion<S> base;
  base.gravity_mps2 = boom.R_mount.transpose() * gravity_truck_mps2;
  const VecN<S, N> zero = VecN<S, N>::Zero();
  rnea(boom, data, q, zero, zero, base);
  return cg_wrench(boom, mount_wrench(data));
}

// Joint positions to try, per joint: count[j] values in values[j].
template <typename S, int N, int kMaxValues = 16>
struct PoseGrid {
  std::array<std::array<S, kMaxValues>, N> values{};
  std::array<int, N> count{};

  // count evenly spaced values from lo to hi (both included; one value: lo).
  void set_uniform(int joint, S lo, S hi, int n) {
    const std::size_t j = static_cast<std::size_t>(joint);
    count[j] = n < 1 ? 1 : (n > kMaxValues ? kMaxValues : n);
    for (int k = 0; k < count[j]; ++k) {
      values[j][static_cast<std::size_t>(k)] =
          count[j] == 1 ? lo : lo + (hi - lo) * S(k) / S(count[j] - 1);
    }
  }
  std::size_t size() const {
    std::size_t n = 1;
    for (int c : count) n *= static_cast<std::size_t>(c);
    return n;
  }
  // The k-th pose (k < size()), the first joint varying slowest.
  VecN<S, N> pose(std::size_t k) const {
    VecN<S, N> q;
    for (int j = N - 1; j >= 0; --j) {
      const std::size_t jj = static_cast<std::size_t>(j);
      const std::size_t c = static_cast<std::size_t>(count[jj]);
      q[j] = values[jj][k % c];
      k /= c;
    }
    return q;
  }
};

// Worst case over every pose of the grid for each gravity direction. The boom
// model carries the payload under test. Case index = gravity * grid.size() + pose.
template <typename S, int N, int M>
StabilityCheck<S> check_boom_poses(const Model<S, N>& boom, Data<S, N>& data,
                                   const TruckModel<S>& truck, const PoseGrid<S, N, M>& grid,
                                   const Vec3<S>* gravities_mps2, std::size_t gravity_count,
                                   const StabilityThresholds<S>& thr) {
  StabilityCheck<S> c;
  detail::start_check(c);
  const std::size_t poses = grid.size();
  for (std::size_t g = 0; g < gravity_count; ++g) {
    for (std::size_t k = 0; k < poses; ++k) {
      TruckInputs<S> in;
      in.gravity_mps2 = gravities_mps2[g];
      in.cg_wrench = held_boom_cg_wrench(boom, data, grid.pose(k), in.gravity_mps2);
      detail::add_case(c, assess_truck(truck, in, thr), g * poses + k);
    }
  }
  detail::finish_check(c);
  return c;
}

enum class A92Status : unsigned char { kOk, kInvalidBoom };

template <typename S>
struct A92Result {
  A92Status status = A92Status::kInvalidBoom;
  StabilityCheck<S> level{};   // 1.5x rated, level ground
  StabilityCheck<S> slope{};   // 1.33x rated, 5 degrees, every slope direction
  std::size_t slope_directions = 0;
  bool pass = false;           // both
};

// ANSI A92.2-style check: boom_params' payload is replaced by 1.5x and 1.33x
// rated_payload_kg; the slope case tries `slope_directions` downhill directions
// evenly around the truck.
template <typename S, int N, int M>
A92Result<S> a92_stability_check(const ModelParams<S, N>& boom_params, S rated_payload_kg,
                                 const TruckModel<S>& truck, const PoseGrid<S, N, M>& grid,
                                 std::size_t slope_directions,
                                 const StabilityThresholds<S>& thr) {
  constexpr std::size_t kMaxDirections = 72;
  A92Result<S> r;
  if (slope_directions < 1) slope_directions = 1;
  if (slope_directions > kMaxDirections) slope_directions = kMaxDirections;
  r.slope_directions = slope_directions;
  Model<S, N> boom;
  Data<S, N> data;
  ModelParams<S, N> p = boom_params;
  const S g = truck.gravity_mps2;
  p.payload.mass_kg = S(1.5) * rated_payload_kg;
  if (!build_model(p, boom).ok()) return r;
  const Vec3<S> level(S(0), S(0), -g);
  r.level = check_boom_poses(boom, data, truck, grid, &level, 1, thr);
  p.payload.mass_kg = S(1.33) * rated_payload_kg;
  if (!build_model(p, boom).ok()) return r;
  std::array<Vec3<S>, kMaxDirections> dirs{};
  const S two_pi = S(6.283185307179586);
  const S five_deg = S(5) * two_pi / S(360);
  for (std::size_t k = 0; k < slope_directions; ++k) {
    dirs[k] = gravity_on_slope(g, five_deg, two_pi * S(k) / S(slope_directions));
  }
  r.slope = check_boom_poses(boom, data, truck, grid, dirs.data(), slope_directions, thr);
  r.status = A92Status::kOk;
  r.pass = r.level.pass && r.slope.pass;
  return r;
}

// The helpers for the default 5-joint boom in double and float; src/truck defines them
// (EXTERN empty), every other user links that code.
#define BOOMRT_BOOM_CASES_INSTANTIATIONS(EXTERN, S, N)                                               \
  EXTERN template Wrench<S> held_boom_cg_wrench<S, N>(const Model<S, N>&, Data<S, N>&,               \
                                                      const VecN<S, N>&, const Vec3<S>&);            \
  EXTERN template StabilityCheck<S> check_boom_poses<S, N, 16>(                                      \
             const Model<S, N>&, Data<S, N>&, const TruckModel<S>&, const PoseGrid<S, N, 16>&,       \
             const Vec3<S>*, std::size_t, const StabilityThresholds<S>&);                            \
  EXTERN template A92Result<S> a92_stability_check<S, N, 16>(const ModelParams<S, N>&, S,            \
                                                             const TruckModel<S>&,                   \
                                                             const PoseGrid<S, N, 16>&, std::size_t, \
                                                             const StabilityThresholds<S>&);

#define BOOMRT_SHIPPED_BOOM_CASES(EXTERN)                \
  BOOMRT_BOOM_CASES_INSTANTIATIONS(EXTERN, double, 5) \
  BOOMRT_BOOM_CASES_INSTANTIATIONS(EXTERN, float, 5)

BOOMRT_SHIPPED_BOOM_CASES(extern)

}  // namespace truck
}  // namespace boomrt
