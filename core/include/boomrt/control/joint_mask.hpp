#pragma once
// One bit per joint (bit i = joint i). Used for "which joints had a fresh sample",
// "which joints saturated", "which samples were rejected": a fixed-size value that
// telemetry can put straight into a CAN signal.
#include <cstdint>

namespace boomrt::control {

using JointMask = std::uint32_t;

template <int N>
constexpr JointMask all_joints() {
  static_assert(N >= 1 && N <= 32, "JointMask holds up to 32 joints");
  return N == 32 ? ~JointMask{0} : ((JointMask{1} << N) - 1U);
}

constexpr JointMask joint_bit(int i) { return JointMask{1} << static_cast<unsigned>(i); }

constexpr bool has_joint(JointMask m, int i) { return (m & joint_bit(i)) != 0U; }

// Finite test written out so that fast-math flags cannot fold it away.
template <typename S>
constexpr bool is_finite(S x) {
  return x == x && x - x == S(0);
}

}  // namespace boomrt::control
