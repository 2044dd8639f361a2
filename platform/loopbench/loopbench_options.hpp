#pragma once
// Command line of boomrt-loopbench. Every value is checked; a bad one is an error
// with a message (the tool exits 2), never a silent default.
#include <string>

namespace boomrt::loopbench {

// What the synthetic tick's bus carries besides the joint-position sweep.
//   steady:    a set point at 10 Hz, a new target every 5 s, each move (4 s) from rest
//   setpoints: a new target every 1.5 s, so most arrive mid-move and replan
//   faults:    the steady schedule, and the joint positions withheld for 25 ticks
//              every 2 s (HOLD, predicted ticks, re-acquisition, back to RUN)
//   mixed:     setpoints and faults together
enum class Workload : unsigned char { kSteady, kSetPoints, kFaults, kMixed };
const char* to_string(Workload w);
bool parse_workload(const char* s, Workload& out);

struct LoopbenchOptions {
  double seconds = 0;        // required, (0, 86400]
  double rate_hz = 1000;     // [1, 100000]
  bool rt = false;           // SCHED_FIFO + mlockall for the loop, -p/-m for cyclictest
  bool json = false;
  int priority = 80;         // SCHED_FIFO 1..99 with --rt
  int cpu = -1;              // pin the loop and cyclictest to this CPU (-1: the first CPU allowed)
  double prepare_lead_us = 0;  // LoopConfig::prepare_lead_ns in us; 0: off, < the period
  bool run_cyclictest = true;
  Workload workload = Workload::kMixed;
  std::string config_path;   // the machine file; empty: the default one beside the executable
};

enum class ParseOutcome { kRun, kHelp, kVersion, kError };

ParseOutcome parse_loopbench_args(int argc, const char* const* argv, LoopbenchOptions& out, std::string& error);
const char* loopbench_usage();

}  // namespace boomrt::loopbench
