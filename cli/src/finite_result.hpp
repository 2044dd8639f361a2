#pragma once
// The last guard before a result is printed: every number of it finite. The inputs
// are bounded where they enter (input_limits.hpp); a machine file's own numbers can
// still overflow, and then the tool says so and prints nothing, rather than a NaN
// table or a tip-over that is only arithmetic.
#include <cmath>
#include <cstdio>

#include "boomrt/dynamics/types.hpp"
#include "boomrt/truck/assessment.hpp"

namespace boomrt::cli {

inline bool finite(const Wrench<double>& w) { return w.force_N.allFinite() && w.moment_Nm.allFinite(); }

inline bool finite(const truck::TruckAssessment<double>& a) {
  const truck::Stability<double>& s = a.stability;
  bool ok = finite(a.cg_wrench) && std::isfinite(a.loads.total_N);
  for (const double load : a.loads.load_N) ok = ok && std::isfinite(load);
  for (const double v : {s.min_load_ratio, s.cop_x_m, s.cop_y_m, s.cop_margin_m, s.force_angle_Nrad, s.force_angle_rad}) {
    ok = ok && std::isfinite(v);
  }
  return ok;
}

// False, with one line naming the command and what overflowed, when !ok.
inline bool result_is_finite(const char* command, bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "boomrt %s: %s is not a finite number for these inputs and this machine file; nothing printed\n",
                 command, what);
  }
  return ok;
}

}  // namespace boomrt::cli
