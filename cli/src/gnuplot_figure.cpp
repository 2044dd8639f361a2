#include "gnuplot_figure.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "boomrt/platform/shutdown_signal.hpp"

namespace boomrt::cli {

PlotOutcome draw_gnuplot_figure(const char* command, const std::string& png,
                                const std::function<void(std::ostream&)>& write_data,
                                const std::function<void(std::ostream&, const std::string&)>& write_script) {
  char dir_template[] = "/tmp/boomrt-plot-XXXXXX";
  const char* dir = mkdtemp(dir_template);
  if (dir == nullptr) {
    std::fprintf(stderr, "boomrt %s: cannot create a temporary folder for the plot\n", command);
    return PlotOutcome::kFailed;
  }
  const std::string data = std::string(dir) + "/figure.dat";
  const std::string script = std::string(dir) + "/figure.gp";
  {
    std::ofstream d(data);
    d.precision(17);
    write_data(d);
  }
  {
    std::ofstream g(script);
    write_script(g, data);
  }
  std::string error;
  const PlotOutcome outcome = run_gnuplot(script, {png}, &platform::shutdown_flag(), error);
  std::remove(data.c_str());
  std::remove(script.c_str());
  rmdir(dir);
  if (outcome == PlotOutcome::kFailed) std::fprintf(stderr, "boomrt %s: %s; no plot written\n", command, error.c_str());
  return outcome;
}

}  // namespace boomrt::cli
