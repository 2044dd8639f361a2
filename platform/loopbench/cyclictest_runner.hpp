#pragma once
// Runs cyclictest (Debian rt-tests) with the loop's period and duration and reads
// its histogram, so the loop's wake-up latency can be put beside the OS's own
// floor on the same machine at the same moment. Runs before the loop, never
// during it.
#include <cstdint>
#include <string>

#include "boomrt/platform/duration_histogram.hpp"

namespace boomrt::loopbench {

struct CyclictestSettings {
  std::uint64_t interval_us = 1000;
  std::uint64_t loops = 1000;
  std::uint64_t histogram_max_us = 10000;  // -h: 1 us buckets up to this
  bool rt = false;                          // -m -p priority (SCHED_FIFO)
  int priority = 80;
  int cpu = -1;                             // -a cpu
};

struct CyclictestResult {
  bool ran = false;            // cyclictest ran and its output was read
  std::string error;           // why not
  std::string command;
  std::uint64_t samples = 0;   // histogram total + overflows
  std::uint64_t overflows = 0; // samples above histogram_max_us (percentiles there read as max)
  // us; percentiles are 1 us bucket midpoints (b + 0.5); min, mean, max are
  // cyclictest's own whole (truncated) microseconds
  platform::DistributionSummary latency{};
};

// The cyclictest executable on PATH, or "" when it is not installed.
std::string find_cyclictest();

std::string cyclictest_command(const std::string& executable, const CyclictestSettings& s);

// Parses the output of `cyclictest -q -h N -t 1`. false and error set when the
// output has no histogram or no summary lines.
bool parse_cyclictest_output(const std::string& text, CyclictestResult& out);

// find + run + parse. result.ran false (with error) when it is missing or fails.
CyclictestResult run_cyclictest(const CyclictestSettings& s);

}  // namespace boomrt::loopbench
