#pragma once
// The polar plot of `boomrt tip --grid`: over the work envelope seen from above
// (turntable heading, reach from its axis), the minimum wheel-load ratio the
// stability-optimal shape gains over the naive one, the best over the grid's heights.
#include <string>
#include <vector>

#include "boomrt/sim/gnuplot.hpp"
#include "tip_grid.hpp"

namespace boomrt::cli {

// `title` and `subtitle`: the plot's two title lines.
PlotOutcome plot_tip_grid(const std::string& png, const std::vector<TipGridPoint>& points, const std::string& title,
                          const std::string& subtitle);

}  // namespace boomrt::cli
