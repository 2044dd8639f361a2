#pragma once
// One figure drawn by the tools' gnuplot driver from a data file and a script the
// caller writes: both in a fresh temporary folder (removed afterwards), the PNG to
// PNG.tmp and renamed into place on success; Ctrl-C while drawing is reported.
#include <functional>
#include <ostream>
#include <string>

#include "boomrt/sim/gnuplot.hpp"

namespace boomrt::cli {

// `write_script(out, data_path)` writes the commands, which must draw into
// gnuplot_quoted(png + ".tmp"). Failures are printed as "boomrt COMMAND: ...".
PlotOutcome draw_gnuplot_figure(const char* command, const std::string& png,
                                const std::function<void(std::ostream&)>& write_data,
                                const std::function<void(std::ostream&, const std::string&)>& write_script);

}  // namespace boomrt::cli
