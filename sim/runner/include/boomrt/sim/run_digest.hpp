#pragma once
// A few lines of a simulation run for people: settling, overshoot, steady-state
// error, stability, the fault reactions and where the files are (the table
// `boomrt sim` prints without --json).
#include <cstdio>

#include "boomrt/sim/closed_loop.hpp"
#include "boomrt/sim/run_statistics.hpp"

namespace boomrt::cli {

template <int N>
void print_run_digest(std::FILE* out, const ClosedLoop<N>& loop, const RunStatistics<N>& stats);

extern template void print_run_digest<4>(std::FILE*, const ClosedLoop<4>&, const RunStatistics<4>&);
extern template void print_run_digest<5>(std::FILE*, const ClosedLoop<5>&, const RunStatistics<5>&);

}  // namespace boomrt::cli
