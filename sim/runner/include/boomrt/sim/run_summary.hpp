#pragma once
// summary.json of a simulation run: the scenario and how it ran, truth and belief
// about the payload, the step response, the stability minima, the final wrenches and
// attitude, the sensors, the ECU's and the boom node's counters, the fault reactions
// and where the other files are. docs/sim.md lists the keys.
#include <cstdint>
#include <string>

#include "boomrt/sim/closed_loop.hpp"
#include "boomrt/sim/run_statistics.hpp"

namespace boomrt::cli {

// What the summary says of the run beyond the loop and its statistics.
struct RunEnd {
  bool interrupted = false;
  double wall_s = 0;
  std::string plot_error;          // empty when the plots were drawn or not asked for
  std::size_t csv_rows = 0;
  std::uint64_t captured_frames = 0;  // with --candump
};

// summary.json's text (with its final newline).
template <int N>
std::string run_summary_json(const ClosedLoop<N>& loop, const RunStatistics<N>& stats, const RunEnd& end);

extern template std::string run_summary_json<4>(const ClosedLoop<4>&, const RunStatistics<4>&, const RunEnd&);
extern template std::string run_summary_json<5>(const ClosedLoop<5>&, const RunStatistics<5>&, const RunEnd&);

}  // namespace boomrt::cli
