#include "loopbench_options.hpp"

#include <cstring>

#include "boomrt/platform/parse_number.hpp"

namespace boomrt::loopbench {

using platform::parse_double;
using platform::parse_int;

const char* to_string(Workload w) {
  switch (w) {
    case Workload::kSteady: return "steady";
    case Workload::kSetPoints: return "setpoints";
    case Workload::kFaults: return "faults";
    case Workload::kMixed: return "mixed";
  }
  return "?";
}

bool parse_workload(const char* s, Workload& out) {
  for (const Workload w : {Workload::kSteady, Workload::kSetPoints, Workload::kFaults, Workload::kMixed}) {
    if (std::strcmp(s, to_string(w)) == 0) {
      out = w;
      return true;
    }
  }
  return false;
}

const char* loopbench_usage() {
  return "usage: boomrt-loopbench --seconds S [--rate HZ] [--rt] [--priority P] [--cpu N]\n"
         "                        [--prepare-lead-us US] [--config FILE] [--no-cyclictest] [--json]\n"
         "                        [--workload steady|setpoints|faults|mixed]\n"
         "       boomrt-loopbench --version | --help\n"
         "  Runs the 1 kHz loop with the synthetic tick (RNE, wrenches, mass matrix, CAN\n"
         "  round trip over the in-process bus) for S seconds, right after cyclictest with\n"
         "  the same period and duration, and prints both side by side.\n"
         "  --seconds S      run time of each of the two runs, 0 < S <= 86400\n"
         "  --rate HZ        loop rate, 1..100000 (default 1000)\n"
         "  --rt             SCHED_FIFO (priority P, default 80) and mlockall for both\n"
         "  --cpu N          pin the loop and cyclictest to CPU N (default: the first CPU\n"
         "                   this process may use, where cyclictest puts its thread)\n"
         "  --prepare-lead-us US  wake US before each release, warm the tick up on a copy\n"
         "                   of its state, spin to the release (default 0: off)\n"
         "  --config FILE    machine file (default: share/boomrt/config/f450_boom.toml of the\n"
         "                   install or build tree, beside this executable)\n"
         "  --no-cyclictest  skip the cyclictest run (\"cyclictest\": null)\n"
         "  --workload W     what the bus carries besides the sweep (default mixed):\n"
         "                   steady     a new target every 5 s, each planned at rest\n"
         "                   setpoints  a new target every 1.5 s, mid-move: replans\n"
         "                   faults     steady, and the positions withheld 25 ticks every\n"
         "                              2 s: HOLD, re-acquisition, back to RUN\n"
         "                   mixed      setpoints and faults; the compute time is also\n"
         "                              reported per path class (docs/runtime.md)\n"
         "  --json           one JSON object on stdout instead of the table\n";
}

ParseOutcome parse_loopbench_args(int argc, const char* const* argv, LoopbenchOptions& out, std::string& error) {
  out = LoopbenchOptions{};
  bool have_seconds = false;
  for (int i = 1; i < argc; ++i) {
    const char* arg = argv[i];
    const bool has_value = i + 1 < argc;
    auto value_of = [&](const char* name) -> const char* {
      if (!has_value) {
        error = std::string(name) + " needs a value";
        return nullptr;
      }
      return argv[++i];
    };
    if (std::strcmp(arg, "--help") == 0 || std::strcmp(arg, "-h") == 0) return ParseOutcome::kHelp;
    if (std::strcmp(arg, "--version") == 0) return ParseOutcome::kVersion;
    if (std::strcmp(arg, "--rt") == 0) {
      out.rt = true;
    } else if (std::strcmp(arg, "--json") == 0) {
      out.json = true;
    } else if (std::strcmp(arg, "--no-cyclictest") == 0) {
      out.run_cyclictest = false;
    } else if (std::strcmp(arg, "--seconds") == 0) {
      const char* v = value_of("--seconds");
      if (v == nullptr) return ParseOutcome::kError;
      if (!parse_double(v, out.seconds) || !(out.seconds > 0) || out.seconds > 86400) {
        error = std::string("--seconds: '") + v + "' is not a number of seconds in (0, 86400]";
        return ParseOutcome::kError;
      }
      have_seconds = true;
    } else if (std::strcmp(arg, "--rate") == 0) {
      const char* v = value_of("--rate");
      if (v == nullptr) return ParseOutcome::kError;
      if (!parse_double(v, out.rate_hz) || out.rate_hz < 1 || out.rate_hz > 100000) {
        error = std::string("--rate: '") + v + "' is not a rate in Hz in [1, 100000]";
        return ParseOutcome::kError;
      }
    } else if (std::strcmp(arg, "--priority") == 0) {
      const char* v = value_of("--priority");
      if (v == nullptr) return ParseOutcome::kError;
      if (!parse_int(v, 1, 99, out.priority)) {
        error = std::string("--priority: '") + v + "' is not a SCHED_FIFO priority in 1..99";
        return ParseOutcome::kError;
      }
    } else if (std::strcmp(arg, "--cpu") == 0) {
      const char* v = value_of("--cpu");
      if (v == nullptr) return ParseOutcome::kError;
      if (!parse_int(v, 0, 1023, out.cpu)) {
        error = std::string("--cpu: '") + v + "' is not a CPU number in 0..1023";
        return ParseOutcome::kError;
      }
    } else if (std::strcmp(arg, "--prepare-lead-us") == 0) {
      const char* v = value_of("--prepare-lead-us");
      if (v == nullptr) return ParseOutcome::kError;
      if (!parse_double(v, out.prepare_lead_us) || !(out.prepare_lead_us >= 0) || out.prepare_lead_us > 1e6) {
        error = std::string("--prepare-lead-us: '") + v + "' is not a time in us in [0, 1e6]";
        return ParseOutcome::kError;
      }
    } else if (std::strcmp(arg, "--workload") == 0) {
      const char* v = value_of("--workload");
      if (v == nullptr) return ParseOutcome::kError;
      if (!parse_workload(v, out.workload)) {
        error = std::string("--workload: '") + v + "' is not one of steady, setpoints, faults, mixed";
        return ParseOutcome::kError;
      }
    } else if (std::strcmp(arg, "--config") == 0) {
      const char* v = value_of("--config");
      if (v == nullptr) return ParseOutcome::kError;
      if (*v == '\0') {
        error = "--config needs a file";  // an empty path would mean the default file
        return ParseOutcome::kError;
      }
      out.config_path = v;
    } else {
      error = std::string("unknown argument '") + arg + "'";
      return ParseOutcome::kError;
    }
  }
  if (!have_seconds) {
    error = "--seconds S is required";
    return ParseOutcome::kError;
  }
  if (out.prepare_lead_us * 1e-6 * out.rate_hz >= 1.0) {
    error = "--prepare-lead-us must be shorter than the period (1 / --rate)";
    return ParseOutcome::kError;
  }
  const double ticks = out.seconds * out.rate_hz;
  if (ticks < 1) {
    error = "--seconds x --rate gives less than one tick";
    return ParseOutcome::kError;
  }
  return ParseOutcome::kRun;
}

}  // namespace boomrt::loopbench
