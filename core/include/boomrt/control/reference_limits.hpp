#pragma once
// The reference generator's per-joint limits: position range, velocity and
// acceleration bounds, and their check.
#include "boomrt/control/joint_mask.hpp"
#include "boomrt/dynamics/types.hpp"

namespace boomrt::control {

template <typename S, int N>
struct ReferenceLimits {
  VecN<S, N> q_min = VecN<S, N>::Constant(S(-1));     // [rad] or [m]
  VecN<S, N> q_max = VecN<S, N>::Constant(S(1));
  VecN<S, N> qd_max = VecN<S, N>::Constant(S(0.5));   // [rad/s] or [m/s], > 0
  VecN<S, N> qdd_max = VecN<S, N>::Constant(S(1));    // [rad/s^2] or [m/s^2], > 0
};

enum class ReferenceConfigError : unsigned char { kOk, kNonFinite, kLimitsReversed, kRateLimitNotPositive };

template <typename S, int N>
ReferenceConfigError validate(const ReferenceLimits<S, N>& l) {
  for (int i = 0; i < N; ++i) {
    if (!is_finite(l.q_min[i]) || !is_finite(l.q_max[i]) || !is_finite(l.qd_max[i]) ||
        !is_finite(l.qdd_max[i])) {
      return ReferenceConfigError::kNonFinite;
    }
    if (l.q_min[i] > l.q_max[i]) return ReferenceConfigError::kLimitsReversed;
    if (!(l.qd_max[i] > S(0)) || !(l.qdd_max[i] > S(0))) {
      return ReferenceConfigError::kRateLimitNotPositive;
    }
  }
  return ReferenceConfigError::kOk;
}

inline const char* to_string(ReferenceConfigError e) {
  switch (e) {
    case ReferenceConfigError::kOk: return "ok";
    case ReferenceConfigError::kNonFinite: return "reference limit is not finite";
    case ReferenceConfigError::kLimitsReversed: return "reference q_min > q_max";
    case ReferenceConfigError::kRateLimitNotPositive: return "reference qd_max and qdd_max must be > 0";
  }
  return "unknown reference config error";
}

}  // namespace boomrt::control
