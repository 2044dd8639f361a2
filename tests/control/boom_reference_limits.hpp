#pragma once
// The reference generator's limits for the paper's 4-joint boom, as the reference
// generator's tests use them.
#include "boomrt/control/reference_limits.hpp"

namespace boomrt::test {

inline control::ReferenceLimits<double, 4> boom_limits() {
  control::ReferenceLimits<double, 4> l;
  l.q_min << -0.26, 0.0, -0.235, 0.0;
  l.q_max << 6.45, 1.57, 1.39, 1.32;
  l.qd_max << 0.3, 0.2, 0.25, 0.4;
  l.qdd_max << 0.3, 0.2, 0.3, 0.5;
  return l;
}

}  // namespace boomrt::test
