#pragma once
// PNG plots of a simulation run from its CSV, drawn by Debian's gnuplot: one
// figure per quantity the paper's Figures 8-15 show (joint angles, joint torques,
// base moments, base forces) plus wheel loads and stability, drawn through the
// tools' one gnuplot driver (gnuplot.hpp): each PNG is written to NAME.tmp and
// renamed when gnuplot succeeded, nothing reaches stdout, Ctrl-C stops it.
#include <atomic>
#include <string>
#include <vector>

namespace boomrt::cli {

struct PlotSeries {
  std::string column;  // CSV column name
  std::string title;   // legend
  double scale = 1;    // e.g. rad -> deg
};

struct PlotSpec {
  std::string file;    // PNG file name inside the run folder
  std::string title;
  std::string ylabel;
  std::vector<PlotSeries> series;
  bool steps = false;  // draw as steps (modes, flags)
};

// The plots a run draws, by file name inside its folder.
inline const char* const kRunPlotFiles[] = {"joint_angles.png", "joint_extension.png", "joint_torques.png",
                                            "base_moments.png", "base_forces.png",     "wheel_loads.png",
                                            "stability.png"};

// Draws every plot; on failure `error` says which and why, and no partial PNG is
// left. `stop` (may be null): the shutdown flag; set while drawing, the plots are
// abandoned and `error` says it was interrupted.
bool write_plots(const std::string& dir, const std::string& csv_file, const std::vector<std::string>& header,
                 const std::vector<PlotSpec>& plots, const std::string& run_title, std::string& error,
                 const std::atomic<bool>* stop = nullptr);

// Before a run writes into `dir`: removes what an earlier, interrupted or failed run
// left there, every *.tmp file and the run plots (kRunPlotFiles), so no stale plot
// stands beside new results. False with `error` when a file cannot be removed.
bool remove_stale_run_files(const std::string& dir, std::string& error);

}  // namespace boomrt::cli
