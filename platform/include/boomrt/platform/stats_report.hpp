#pragma once
// Prints a loop's statistics: a human table on exit, and JSON fragments for tools.
// Called outside the real-time loop (stdio may allocate its buffers).
#include <cstdio>

#include "boomrt/platform/duration_histogram.hpp"
#include "boomrt/platform/loop_statistics.hpp"

namespace boomrt::platform {

// Several lines: ticks, overruns, then latency and compute min/mean/p50/p99/p99.9/max.
void print_loop_report(std::FILE* out, const LoopStatsSnapshot& stats) noexcept;

// {"min": .., "mean": .., "p50": .., "p99": .., "p999": .., "max": ..} in microseconds.
void write_summary_json(std::FILE* out, const DistributionSummary& s) noexcept;

}  // namespace boomrt::platform
