#include "tip_grid_plot.hpp"

#include <map>
#include <utility>

#include "gnuplot_figure.hpp"

namespace boomrt::cli {

PlotOutcome plot_tip_grid(const std::string& png, const std::vector<TipGridPoint>& points, const std::string& title,
                          const std::string& subtitle) {
  // The best gain over the heights at each (heading, reach) that has a reachable target.
  std::map<std::pair<double, double>, double> best;
  for (const TipGridPoint& p : points) {
    if (!p.reachable) continue;
    const auto key = std::make_pair(p.heading_deg, p.reach_m);
    const double gain = p.chosen_ratio - p.naive_ratio;
    const auto it = best.find(key);
    if (it == best.end() || gain > it->second) best[key] = gain;
  }
  const auto data = [&](std::ostream& d) {
    for (const auto& [key, gain] : best) d << key.first << " " << key.second << " " << gain << "\n";
  };
  const auto script = [&](std::ostream& g, const std::string& data_path) {
    g << "set terminal pngcairo size 900,900 font 'sans,11'\n"
      << "set output " << gnuplot_quoted(png + ".tmp") << "\n"
      << "set title " << gnuplot_quoted(title) << ".\"\\n\"." << gnuplot_quoted(subtitle) << " noenhanced\n"
      << "set polar\nset angles degrees\nset size square\nset grid polar 30\n"
      << "set theta counterclockwise top\nset rtics\nunset border\nunset xtics\nunset ytics\n"
      << "set rrange [0:10.5]\nset cblabel 'min wheel-load ratio gained (best over heights)'\n"
      << "set palette defined (0 'grey90', 0.01 'skyblue', 0.02 'blue', 0.03 'navy')\nunset key\n"
      << "plot " << gnuplot_quoted(data_path) << " using 1:2:3 with points pt 7 ps 2.2 lc palette\n";
  };
  return draw_gnuplot_figure("tip", png, data, script);
}

}  // namespace boomrt::cli
