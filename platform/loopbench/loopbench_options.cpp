#include "loopbench_options.hpp"

#include <cstring>
#include <vector>

#include "boomrt/tool_options/option_parser.hpp"

namespace boomrt::loopbench {

using tool_options::read_double;
using tool_options::read_int;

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

namespace {

const std::vector<tool_options::OptionSpec> kOptions = {
    {"seconds", true, ""},        {"rate", true, ""},     {"rt", false, ""},
    {"priority", true, ""},       {"cpu", true, ""},      {"prepare-lead-us", true, ""},
    {"config", true, ""},         {"no-cyclictest", false, ""}, {"json", false, ""},
    {"workload", true, ""},       {"help", false, ""},    {"version", false, ""},
};

}  // namespace

ParseOutcome parse_loopbench_args(int argc, const char* const* argv, LoopbenchOptions& out, std::string& error) {
  out = LoopbenchOptions{};
  tool_options::Args args;
  if (!args.parse(argc, argv, 1, kOptions, error)) return ParseOutcome::kError;
  if (args.has("help")) return ParseOutcome::kHelp;
  if (args.has("version")) return ParseOutcome::kVersion;
  out.rt = args.has("rt");
  out.json = args.has("json");
  out.run_cyclictest = !args.has("no-cyclictest");
  if (!args.has("seconds")) {
    error = "--seconds S is required";
    return ParseOutcome::kError;
  }
  if (!read_double(args, "seconds", {0, 86400, true, "a number of seconds in (0, 86400]"}, out.seconds, error) ||
      !read_double(args, "rate", {1, 100000, false, "a rate in Hz in [1, 100000]"}, out.rate_hz, error) ||
      !read_int(args, "priority", 1, 99, "a SCHED_FIFO priority in 1..99", out.priority, error) ||
      !read_int(args, "cpu", 0, 1023, "a CPU number in 0..1023", out.cpu, error) ||
      !read_double(args, "prepare-lead-us", {0, 1e6, false, "a time in us in [0, 1e6]"}, out.prepare_lead_us,
                   error)) {
    return ParseOutcome::kError;
  }
  if (const auto w = args.value("workload")) {
    if (!parse_workload(w->c_str(), out.workload)) {
      error = "--workload: '" + *w + "' is not one of steady, setpoints, faults, mixed";
      return ParseOutcome::kError;
    }
  }
  if (const auto c = args.value("config")) {
    if (c->empty()) {
      error = "--config needs a file";  // an empty path would mean the default file
      return ParseOutcome::kError;
    }
    out.config_path = *c;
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
