#pragma once
// The stability-optimal shape against the naive one over the work envelope: a polar
// grid of tip targets around the turntable (headings, reaches from its axis, heights
// above the ground), each searched from the stowed boom. `boomrt tip --grid` prints
// the statistics and can draw the margin gained.
#include <algorithm>
#include <cmath>
#include <vector>

#include "boomrt/truck/stable_tip_shape.hpp"

namespace boomrt::cli {

// 12 headings x 17 reaches x 16 heights = 3,264 targets; the level-platform envelope of
// the default boom is a band across them (its upper boom cannot fold back on the lower).
struct TipGridSpec {
  double heading_step_deg = 30.0;
  double reach_min_m = 2.0, reach_max_m = 10.0;    // from the turntable's axis
  double height_min_m = 2.5, height_max_m = 10.0;  // above the ground
  double spacing_m = 0.5;
};

struct TipGridPoint {
  double heading_deg = 0, reach_m = 0, height_m = 0;
  bool reachable = false;
  double chosen_ratio = 0, naive_ratio = 0;
  double chosen_cop_m = 0, naive_cop_m = 0;
};

struct TipGridSummary {
  int targets = 0;
  int reachable = 0;
  double ratio_gain_median = 0, ratio_gain_worst = 0, ratio_gain_best = 0;
  double cop_gain_median_m = 0, cop_gain_worst_m = 0, cop_gain_best_m = 0;
  int naive_at_limit = 0;           // naive CoP margin at or below the envelope's limit: stopped short
  int reached_only_by_morphing = 0;  // of those, the chosen shape is above the limit
  int naive_below_warning = 0;       // naive CoP margin below the warning level: slowed
  int chosen_above_warning_of_those = 0;
};

inline double median_of(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Every grid target searched from `q_stowed`; the boom's and truck's frames as the
// search is configured.
template <int N>
std::vector<TipGridPoint> run_tip_grid(truck::StableTipShape<double, N>& search, const Model<double, N>& boom,
                                       const Vec3<double>& gravity_truck, const VecN<double, N>& q_stowed,
                                       const TipGridSpec& spec) {
  std::vector<TipGridPoint> out;
  const Vec3<double> axis = boom.mount_position_m;  // the turntable's axis passes through frame 0
  const int reaches = static_cast<int>(std::lround((spec.reach_max_m - spec.reach_min_m) / spec.spacing_m)) + 1;
  const int heights = static_cast<int>(std::lround((spec.height_max_m - spec.height_min_m) / spec.spacing_m)) + 1;
  for (double h = 0; h < 360.0 - 1e-9; h += spec.heading_step_deg) {
    for (int ir = 0; ir < reaches; ++ir) {
      for (int iz = 0; iz < heights; ++iz) {
        const double r = spec.reach_min_m + ir * spec.spacing_m;
        const double z = spec.height_min_m + iz * spec.spacing_m;
        TipGridPoint p;
        p.heading_deg = h;
        p.reach_m = r;
        p.height_m = z;
        const double a = h * M_PI / 180.0;
        const Vec3<double> target(axis.x() + r * std::cos(a), axis.y() + r * std::sin(a),
                                  search.ground_z_truck_m() + z);
        const auto& res = search.solve(target, gravity_truck, q_stowed);
        p.reachable = res.verdict == truck::TipShapeVerdict::kOk;
        if (p.reachable) {
          p.chosen_ratio = search.chosen().min_load_ratio;
          p.naive_ratio = search.naive().min_load_ratio;
          p.chosen_cop_m = search.chosen().cop_margin_m;
          p.naive_cop_m = search.naive().cop_margin_m;
        }
        out.push_back(p);
      }
    }
  }
  return out;
}

inline TipGridSummary summarise_tip_grid(const std::vector<TipGridPoint>& points, double warning_m, double limit_m) {
  TipGridSummary s;
  std::vector<double> ratio, cop;
  for (const TipGridPoint& p : points) {
    ++s.targets;
    if (!p.reachable) continue;
    ++s.reachable;
    ratio.push_back(p.chosen_ratio - p.naive_ratio);
    cop.push_back(p.chosen_cop_m - p.naive_cop_m);
    if (p.naive_cop_m <= limit_m) {
      ++s.naive_at_limit;
      s.reached_only_by_morphing += p.chosen_cop_m > limit_m;
    }
    if (p.naive_cop_m < warning_m) {
      ++s.naive_below_warning;
      s.chosen_above_warning_of_those += p.chosen_cop_m >= warning_m;
    }
  }
  if (!ratio.empty()) {
    s.ratio_gain_median = median_of(ratio);
    s.ratio_gain_worst = *std::min_element(ratio.begin(), ratio.end());
    s.ratio_gain_best = *std::max_element(ratio.begin(), ratio.end());
    s.cop_gain_median_m = median_of(cop);
    s.cop_gain_worst_m = *std::min_element(cop.begin(), cop.end());
    s.cop_gain_best_m = *std::max_element(cop.begin(), cop.end());
  }
  return s;
}

}  // namespace boomrt::cli
