#pragma once
// The figures of a simulation run, drawn from its run.csv by write_plots
// (run_plots.hpp): joint angles, prismatic joints, applied efforts, the mount's
// moments and forces, wheel loads, stability margins and the envelope.
#include <string>
#include <vector>

#include "boomrt/sim/machine_loader.hpp"
#include "boomrt/sim/run_plots.hpp"

namespace boomrt::cli {

// Which run.csv columns go in which PNG, for the machine's joints.
template <int N>
std::vector<PlotSpec> sim_plot_specs(const LoadedMachine<N>& machine);

// Draws them into `dir` from `csv_file` (its `header`); false with `error` when not.
template <int N>
bool write_sim_plots(const LoadedMachine<N>& machine, const std::string& dir, const std::string& csv_file,
                     const std::vector<std::string>& header, const std::string& run_title, std::string& error) {
  return write_plots(dir, csv_file, header, sim_plot_specs(machine), run_title, error);
}

extern template std::vector<PlotSpec> sim_plot_specs<4>(const LoadedMachine<4>&);
extern template std::vector<PlotSpec> sim_plot_specs<5>(const LoadedMachine<5>&);

}  // namespace boomrt::cli
