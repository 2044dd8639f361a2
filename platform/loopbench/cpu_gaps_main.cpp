// boomrt-cpu-gaps: how often, and for how long, a real-time thread loses its CPU.
// A SCHED_FIFO thread pinned to one CPU reads CLOCK_MONOTONIC back to back for S
// seconds; every gap of 1 us or more between two reads is time the thread did not
// run (an interrupt, a kernel thread above it, or the hypervisor taking the vCPU).
// Compared with the guest's own interrupt count (/proc/interrupts) over the same
// time, it tells guest interrupts from time the host takes, which no code of the
// loop can win back. The loop's compute-time tail follows the gaps: a tick of W us
// is hit with probability ~ rate x W.
//   usage: boomrt-cpu-gaps --seconds S [--cpu N] [--priority P] | --version | --help
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "boomrt/platform/realtime_setup.hpp"
#include "boomrt/tool_options/option_parser.hpp"
#include "boomrt/version.hpp"

namespace {

constexpr const char* kUsage =
    "usage: boomrt-cpu-gaps --seconds S [--cpu N] [--priority P]\n"
    "       boomrt-cpu-gaps --version | --help\n"
    "  Spins a SCHED_FIFO thread on CPU N (default 0) at priority P (default 80) for S\n"
    "  seconds (0 < S <= 600) and prints how many gaps of 1 us or more it saw per second,\n"
    "  by length, and the share of the time they took.\n";

std::uint64_t now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1'000'000'000ULL + static_cast<std::uint64_t>(ts.tv_nsec);
}

struct GapBin {
  const char* name;
  std::uint64_t upper_ns;  // exclusive
  std::uint64_t count;
};

const std::vector<boomrt::tool_options::OptionSpec> kOptions = {
    {"seconds", true, ""}, {"cpu", true, ""}, {"priority", true, ""}, {"help", false, ""}, {"version", false, ""}};

}  // namespace

int main(int argc, char** argv) {
  namespace opts = boomrt::tool_options;
  double seconds = 0;
  int cpu = 0;
  int priority = 80;
  opts::Args args;
  if (const auto done = opts::parse_or_answer("boomrt-cpu-gaps", kUsage, BOOMRT_VERSION_STRING, argc, argv, 1, kOptions,
                                              args)) {
    return *done;
  }
  std::string error;
  if (!args.has("seconds")) return opts::usage_error("boomrt-cpu-gaps", "--seconds S is required");
  if (!opts::read_double(args, "seconds", {0, 600, true, "a number of seconds in (0, 600]"}, seconds, error) ||
      !opts::read_int(args, "cpu", 0, 1023, "a CPU number in 0..1023", cpu, error) ||
      !opts::read_int(args, "priority", 1, 99, "a SCHED_FIFO priority in 1..99", priority, error)) {
    return opts::usage_error("boomrt-cpu-gaps", error);
  }

  boomrt::platform::RealtimeConfig rc;
  rc.priority = priority;
  rc.cpu = cpu;
  // Without the pin (setup_realtime says why) it measures wherever it runs; the
  // report line says "any cpu".
  const boomrt::platform::RealtimeReport rt = boomrt::platform::setup_realtime(rc);

  GapBin bins[] = {{"1-2 us", 2'000, 0},        {"2-5 us", 5'000, 0},       {"5-10 us", 10'000, 0},
                   {"10-20 us", 20'000, 0},     {"20-50 us", 50'000, 0},    {"50-100 us", 100'000, 0},
                   {"0.1-1 ms", 1'000'000, 0},  {">= 1 ms", UINT64_MAX, 0}};
  std::uint64_t lost_ns = 0;
  std::uint64_t reads = 0;
  const std::uint64_t start = now_ns();
  const std::uint64_t end = start + static_cast<std::uint64_t>(seconds * 1e9);
  std::uint64_t prev = start;
  while (prev < end) {
    const std::uint64_t t = now_ns();
    const std::uint64_t gap = t - prev;
    ++reads;
    if (gap >= 1'000) {
      lost_ns += gap;
      for (GapBin& b : bins) {
        if (gap < b.upper_ns) {
          ++b.count;
          break;
        }
      }
    }
    prev = t;
  }
  boomrt::platform::release_cpu_dma_latency();

  std::printf("boomrt-cpu-gaps: cpu %d, %.1f s, ", cpu, seconds);
  boomrt::platform::print_realtime_report(stdout, rt);
  std::printf("  %llu clock reads; gaps per second:", static_cast<unsigned long long>(reads));
  for (const GapBin& b : bins) std::printf("  %s %.1f", b.name, static_cast<double>(b.count) / seconds);
  std::printf("\n  time lost in gaps of 1 us or more: %.2f %%\n", 100.0 * static_cast<double>(lost_ns) / (seconds * 1e9));
  return 0;
}
