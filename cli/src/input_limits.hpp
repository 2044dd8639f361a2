#pragma once
// How far the subcommands' numeric inputs may go. Beyond these the models' arithmetic
// stops being exact or overflows into a non-finite result, so an input past them is
// refused where it enters, naming the option, rather than computed and misreported
// (a NaN wrench is no tip-over). The help texts state them.
#include <cstring>

namespace boomrt::cli {

// |q| [rad or m]: the boom's sin/cos kernel (boomrt/dynamics/sincos.hpp) is exact
// below 1e5 rad; a tenth of that leaves room for the joints' offsets.
inline constexpr double kMaxJointPosition = 1e4;
inline constexpr double kMaxJointVelocity = 1e3;      // |qd| [rad/s or m/s]
inline constexpr double kMaxJointAcceleration = 1e5;  // |qdd| [rad/s^2 or m/s^2]
inline constexpr double kMaxPayloadKg = 1e5;          // --payload: 100 t, far past any tip-over
inline constexpr double kMaxSlopeRad = 1.5707963267948966;  // |--slope-roll|, |--slope-pitch|: pi/2

// The bound on every entry of the joint vector option `name` (q, qd, qdd).
inline double joint_vector_bound(const char* name) {
  if (std::strcmp(name, "qd") == 0) return kMaxJointVelocity;
  if (std::strcmp(name, "qdd") == 0) return kMaxJointAcceleration;
  return kMaxJointPosition;
}

}  // namespace boomrt::cli
