#pragma once
// sin and cos of one angle, computed together: once per revolute joint per
// evaluation, on the real-time path. For double, a branch-free Cody-Waite reduction
// to [-pi/4, pi/4] and fdlibm's minimax kernels (error about 1 ulp for |x| < 1e5,
// far beyond any joint angle), about a third of the instructions of libm's sincos.
// Other scalars use <cmath>.
#include <cmath>
#include <cstdint>

namespace boomrt {

template <typename S>
inline void sin_cos(S x, S& s, S& c) {
  s = std::sin(x);
  c = std::cos(x);
}

template <>
inline void sin_cos<double>(double x, double& s, double& c) {
  // Nearest multiple of pi/2 without a libm call: adding 1.5 * 2^52 rounds to an
  // integer in the default rounding mode.
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52
  constexpr double kPio2Hi = 1.57079632673412561417e+00;  // first 33 bits of pi/2
  constexpr double kPio2Lo = 6.07710050650619224932e-11;  // pi/2 - kPio2Hi
  const double kf = (x * kTwoOverPi + kRound) - kRound;
  const double r = (x - kf * kPio2Hi) - kf * kPio2Lo;
  const double z = r * r;
  const double sr =
      r + r * z *
              (-1.66666666666666324348e-01 +
               z * (8.33333333332248946124e-03 +
                    z * (-1.98412698298579493134e-04 +
                         z * (2.75573137070700676789e-06 +
                              z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10)))));
  const double cr =
      1.0 - 0.5 * z +
      z * z *
          (4.16666666666666019037e-02 +
           z * (-1.38888888888741095749e-03 +
                z * (2.48015872894767294178e-05 +
                     z * (-2.75573143513906633035e-07 +
                          z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11)))));
  // Quadrant: 0 -> (s, c), 1 -> (c, -s), 2 -> (-s, -c), 3 -> (-c, s).
  const auto q = static_cast<std::uint32_t>(static_cast<std::int64_t>(kf)) & 3U;
  const bool swap = (q & 1U) != 0;
  const double s0 = swap ? cr : sr;
  const double c0 = swap ? sr : cr;
  s = (q & 2U) != 0 ? -s0 : s0;
  c = ((q + 1U) & 2U) != 0 ? -c0 : c0;
}

}  // namespace boomrt
