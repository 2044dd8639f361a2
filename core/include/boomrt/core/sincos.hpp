#pragma once
// sin and cos of one angle, computed together. The joint loops call this once per
// revolute joint per evaluation.
#include <cmath>

namespace boomrt {

template <typename S>
inline void sin_cos(S x, S& s, S& c) {
  s = std::sin(x);
  c = std::cos(x);
}

}  // namespace boomrt
