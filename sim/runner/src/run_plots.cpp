#include "boomrt/sim/run_plots.hpp"

#include <cstdio>
#include <filesystem>
#include <system_error>

#include "boomrt/sim/atomic_file.hpp"
#include "boomrt/sim/gnuplot.hpp"

namespace boomrt::cli {
namespace {

int column_index(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return static_cast<int>(i) + 1;  // gnuplot counts from 1
  }
  return 0;
}

}  // namespace

bool write_plots(const std::string& dir, const std::string& csv_file, const std::vector<std::string>& header,
                 const std::vector<PlotSpec>& plots, const std::string& run_title, std::string& error,
                 const std::atomic<bool>* stop) {
  std::string script = "set datafile separator ','\n"
                       "set terminal pngcairo size 1000,600 font 'sans,10'\n"
                       "set grid\nset key outside right top\nset xlabel 'time [s]'\n";
  std::vector<std::string> pngs;
  for (const PlotSpec& p : plots) {
    const std::string png = dir + "/" + p.file;
    pngs.push_back(png);
    script += "set output " + gnuplot_quoted(png + ".tmp") + "\n";
    script += "set title " + gnuplot_quoted(run_title + ": " + p.title) + " noenhanced\n";
    script += "set ylabel " + gnuplot_quoted(p.ylabel) + " noenhanced\n";
    std::string plot;
    for (const PlotSeries& s : p.series) {
      const int col = column_index(header, s.column);
      if (col == 0) {
        error = "plot " + p.file + ": no CSV column '" + s.column + "'";
        return false;
      }
      char using_clause[96];
      std::snprintf(using_clause, sizeof using_clause, " using 1:($%d*%.17g)", col, s.scale);
      plot += std::string(plot.empty() ? "plot " : ", ") + gnuplot_quoted(csv_file) + " every ::1" + using_clause +
              (p.steps ? " with steps" : " with lines") + " lw 1.5 title " + gnuplot_quoted(s.title) + " noenhanced";
    }
    script += plot + "\nunset output\n";
  }
  // The script is a .tmp file too: an interrupted run leaves nothing the next one keeps.
  const std::string script_path = dir + "/plots.gp.tmp";
  if (!write_file_atomically(script_path, script)) {
    error = "cannot write " + script_path;
    return false;
  }
  const PlotOutcome outcome = run_gnuplot(script_path, pngs, stop, error);
  std::remove(script_path.c_str());
  return outcome == PlotOutcome::kDrawn;
}

bool remove_stale_run_files(const std::string& dir, std::string& error) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::vector<fs::path> stale;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    bool is_stale = e.path().extension() == ".tmp";
    for (const char* plot : kRunPlotFiles) is_stale = is_stale || name == plot;
    if (is_stale) stale.push_back(e.path());
  }
  if (ec) {
    error = "cannot list " + dir + ": " + ec.message();
    return false;
  }
  for (const fs::path& p : stale) {
    if (!fs::remove(p, ec) && ec) {
      error = "cannot remove the stale " + p.string() + ": " + ec.message();
      return false;
    }
  }
  return true;
}

}  // namespace boomrt::cli
