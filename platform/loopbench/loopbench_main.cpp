// boomrt-loopbench: the loop's timing beside the OS's floor. cyclictest runs first
// with the loop's period, duration and scheduling; then the real PeriodicLoop runs
// the tick for the same time. Both are reported side by side with the ratio of the
// p99 wake-up latencies (on a shared VM only that ratio means anything).
#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "boomrt/machine_file/default_machine_file.hpp"
#include "boomrt/machine_file/machine_config.hpp"
#include "boomrt/platform/allocation_counter.hpp"
#include "boomrt/platform/monotonic_time_source.hpp"
#include "boomrt/platform/periodic_loop.hpp"
#include "boomrt/platform/realtime_setup.hpp"
#include "boomrt/platform/shutdown_signal.hpp"
#include "boomrt/platform/stats_report.hpp"
#include "boomrt/version.hpp"
#include "cyclictest_runner.hpp"
#include "loopbench_options.hpp"
#include "synthetic_tick.hpp"

namespace {

using namespace boomrt;
using loopbench::CyclictestResult;

constexpr int kExitUsage = 2;

void print_row(const char* name, const platform::DistributionSummary& s) {
  std::printf("  %-22s %9.2f %9.2f %9.2f %9.2f %9.2f %9.2f\n", name, s.min_us, s.mean_us, s.p50_us, s.p99_us,
              s.p999_us, s.max_us);
}

// Enough JSON string escaping for an error message.
std::string json_escaped(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

// cyclictest 2.x pins its one thread to the first CPU of its affinity mask when no
// -a is given; the loop runs on that CPU too, so both see the same interrupts.
int first_allowed_cpu() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) != 0) return 0;
  for (int c = 0; c < CPU_SETSIZE; ++c) {
    if (CPU_ISSET(c, &set)) return c;
  }
  return 0;
}

double p99_ratio(const platform::LoopStatsSnapshot& loop, const CyclictestResult& ct) {
  if (!ct.ran || !(ct.latency.p99_us > 0)) return NAN;
  return loop.wake_latency.p99_us / ct.latency.p99_us;
}

void print_table(const loopbench::LoopbenchOptions& o, const platform::RealtimeReport& rt,
                 const platform::LoopStatsSnapshot& s, const CyclictestResult& ct, std::size_t allocations,
                 const loopbench::SyntheticTick& tick) {
  const loopbench::SyntheticTickCounters& tc = tick.counters();
  std::printf("boomrt-loopbench: %.0f Hz for %.1f s, %s, workload %s\n", o.rate_hz, o.seconds,
              o.rt ? "--rt" : "no --rt", loopbench::to_string(o.workload));
  std::printf("  scheduling: ");
  platform::print_realtime_report(stdout, rt);
  if (o.prepare_lead_us > 0) {
    std::printf("  prepare ahead: %.0f us before each release, %llu prepares (mean %.2f us, max %.2f us), "
                "%llu woke too late to prepare\n",
                o.prepare_lead_us, static_cast<unsigned long long>(s.prepares), s.prepare_mean_us, s.prepare_max_us,
                static_cast<unsigned long long>(s.late_prepares));
  }
  if (ct.ran) {
    std::printf("  cyclictest: %s\n", ct.command.c_str());
  } else {
    std::printf("  cyclictest: not run (%s)\n", ct.error.c_str());
  }
  std::printf("  %-22s %9s %9s %9s %9s %9s %9s   [us]\n", "", "min", "mean", "p50", "p99", "p99.9", "max");
  if (ct.ran) print_row("cyclictest latency", ct.latency);
  print_row("boomrt wake latency", s.wake_latency);
  print_row("boomrt compute", s.compute);
  for (int c = 0; c < ecu::kTickPathClasses; ++c) {
    const auto cls = static_cast<ecu::TickPathClass>(c);
    const platform::DistributionSummary d = tick.compute_by_path(cls).summary_us();
    if (d.count == 0) continue;
    const std::string label = std::string("  ") + ecu::to_string(cls) + " (" + std::to_string(d.count) + ")";
    print_row(label.c_str(), d);
  }
  const double ratio = p99_ratio(s, ct);
  if (std::isfinite(ratio)) {
    std::printf("  p99 wake latency, boomrt / cyclictest: %.2f\n", ratio);
  }
  std::printf("  ticks %llu, overruns %llu (in %llu ticks), degraded ticks %llu, allocations %zu\n",
              static_cast<unsigned long long>(s.ticks), static_cast<unsigned long long>(s.overruns),
              static_cast<unsigned long long>(s.overrun_ticks), static_cast<unsigned long long>(s.ticks_degraded),
              allocations);
  std::printf("  CAN round trip: %llu samples decoded, %llu missing, %llu withheld, %llu position and %llu wrench "
              "mismatches\n",
              static_cast<unsigned long long>(tc.samples_decoded), static_cast<unsigned long long>(tc.samples_missing),
              static_cast<unsigned long long>(tc.samples_withheld),
              static_cast<unsigned long long>(tc.position_mismatches),
              static_cast<unsigned long long>(tc.wrench_mismatches));
  std::printf("  percentiles: boomrt from bins %.2f %% wide, cyclictest from 1 us bins%s\n",
              100.0 * s.histogram_resolution,
              ct.ran && ct.overflows > 0 ? " (some above its histogram: read as max)" : "");
}

void print_json(const loopbench::LoopbenchOptions& o, const platform::RealtimeReport& rt,
                const platform::LoopStatsSnapshot& s, const CyclictestResult& ct, std::size_t allocations,
                const loopbench::SyntheticTick& tick) {
  const loopbench::SyntheticTickCounters& tc = tick.counters();
  std::printf("{\"rate_hz\": %.3f, \"seconds\": %.3f, \"rt\": %s, ", o.rate_hz, o.seconds, o.rt ? "true" : "false");
  std::printf("\"workload\": \"%s\", ", loopbench::to_string(o.workload));
  std::printf("\"sched_fifo\": %s, \"memory_locked\": %s, ", rt.sched_fifo ? "true" : "false",
              rt.memory_locked ? "true" : "false");
  std::printf("\"ticks\": %llu, \"overruns\": %llu, \"overrun_ticks\": %llu, \"degraded_ticks\": %llu, ",
              static_cast<unsigned long long>(s.ticks), static_cast<unsigned long long>(s.overruns),
              static_cast<unsigned long long>(s.overrun_ticks), static_cast<unsigned long long>(s.ticks_degraded));
  std::printf("\"allocations\": %zu, ", allocations);
  std::printf("\"can_samples_decoded\": %llu, \"can_samples_withheld\": %llu, \"can_mismatches\": %llu, ",
              static_cast<unsigned long long>(tc.samples_decoded), static_cast<unsigned long long>(tc.samples_withheld),
              static_cast<unsigned long long>(tc.position_mismatches + tc.wrench_mismatches));
  std::printf("\"histogram_resolution\": %.5f, ", s.histogram_resolution);
  std::printf("\"cpu\": %d, \"prepare_lead_us\": %.3f, \"prepares\": %llu, \"late_prepares\": %llu, "
              "\"prepare_max_us\": %.3f, ",
              rt.cpu, o.prepare_lead_us, static_cast<unsigned long long>(s.prepares),
              static_cast<unsigned long long>(s.late_prepares), s.prepare_max_us);
  std::printf("\"compute_us\": ");
  platform::write_summary_json(stdout, s.compute);
  // Per path class (tick_path.hpp): the tick's own clock around its body; every
  // class is present, count 0 when no tick took it.
  std::printf(", \"compute_by_path_us\": {");
  for (int c = 0; c < ecu::kTickPathClasses; ++c) {
    const auto cls = static_cast<ecu::TickPathClass>(c);
    std::printf("%s\"%s\": ", c == 0 ? "" : ", ", ecu::to_string(cls));
    platform::write_summary_json(stdout, tick.compute_by_path(cls).summary_us());
  }
  std::printf("}, \"ticks_by_path\": {");
  for (int c = 0; c < ecu::kTickPathClasses; ++c) {
    const auto cls = static_cast<ecu::TickPathClass>(c);
    std::printf("%s\"%s\": %llu", c == 0 ? "" : ", ", ecu::to_string(cls),
                static_cast<unsigned long long>(tick.compute_by_path(cls).count()));
  }
  std::printf("}");
  std::printf(", \"wake_latency_us\": ");
  platform::write_summary_json(stdout, s.wake_latency);
  std::printf(", \"cyclictest\": ");
  if (ct.ran) {
    std::printf("{\"min\": %.3f, \"mean\": %.3f, \"p50\": %.3f, \"p99\": %.3f, \"p999\": %.3f, \"max\": %.3f, "
                "\"samples\": %llu, \"overflows\": %llu}",
                ct.latency.min_us, ct.latency.mean_us, ct.latency.p50_us, ct.latency.p99_us, ct.latency.p999_us,
                ct.latency.max_us, static_cast<unsigned long long>(ct.samples),
                static_cast<unsigned long long>(ct.overflows));
  } else {
    std::printf("null, \"cyclictest_error\": \"%s\"", json_escaped(ct.error).c_str());
  }
  const double ratio = p99_ratio(s, ct);
  if (std::isfinite(ratio)) {
    std::printf(", \"p99_wake_ratio\": %.4f", ratio);
  } else {
    std::printf(", \"p99_wake_ratio\": null");
  }
  std::printf("}\n");
}

}  // namespace

int main(int argc, char** argv) {
  loopbench::LoopbenchOptions opt;
  std::string error;
  switch (loopbench::parse_loopbench_args(argc, argv, opt, error)) {
    case loopbench::ParseOutcome::kHelp: std::fputs(loopbench::loopbench_usage(), stdout); return 0;
    case loopbench::ParseOutcome::kVersion: std::printf("boomrt-loopbench %s\n", BOOMRT_VERSION_STRING); return 0;
    case loopbench::ParseOutcome::kError:
      std::fprintf(stderr, "boomrt-loopbench: %s (usage: boomrt-loopbench --help)\n", error.c_str());
      return kExitUsage;
    case loopbench::ParseOutcome::kRun: break;
  }
  const long cpus = sysconf(_SC_NPROCESSORS_CONF);
  if (opt.cpu >= 0 && cpus > 0 && opt.cpu >= cpus) {
    std::fprintf(stderr, "boomrt-loopbench: --cpu %d: this machine has CPUs 0..%ld (usage: boomrt-loopbench --help)\n",
                 opt.cpu, cpus - 1);
    return kExitUsage;
  }

  if (opt.cpu < 0) opt.cpu = first_allowed_cpu();

  int joints = 0;
  config::ConfigError cerr;
  if (!config::machine_file_and_joint_count(opt.config_path, joints, cerr)) {
    std::fprintf(stderr, "boomrt-loopbench: %s\n", cerr.to_string().c_str());
    return config::kConfigExitCode;
  }
  if (joints != loopbench::SyntheticTick::kJoints) {
    std::fprintf(stderr, "boomrt-loopbench: %s: %d joints; this tick is built for %d\n", opt.config_path.c_str(),
                 joints, loopbench::SyntheticTick::kJoints);
    return config::kConfigExitCode;
  }
  config::MachineConfig<5> machine;
  if (!config::load_machine<5>(opt.config_path, machine, cerr)) {
    std::fprintf(stderr, "boomrt-loopbench: %s\n", cerr.to_string().c_str());
    return config::kConfigExitCode;
  }

  const std::uint64_t period_ns = static_cast<std::uint64_t>(std::llround(1e9 / opt.rate_hz));
  const std::uint64_t ticks = static_cast<std::uint64_t>(std::llround(opt.seconds * opt.rate_hz));
  auto tick = std::make_unique<loopbench::SyntheticTick>();  // 100+ KiB: off the stack
  if (!tick->init(machine, static_cast<double>(period_ns) * 1e-9, error, opt.workload)) {
    std::fprintf(stderr, "boomrt-loopbench: %s\n", error.c_str());
    return 1;
  }

  if (!platform::install_shutdown_handlers()) {
    std::perror("boomrt-loopbench: sigaction");
    return 1;
  }

  // The OS's floor first, with the same period, duration and scheduling.
  CyclictestResult ct;
  if (opt.run_cyclictest) {
    loopbench::CyclictestSettings cs;
    cs.interval_us = (period_ns + 500) / 1000;
    cs.loops = ticks;
    cs.histogram_max_us = std::max<std::uint64_t>(10000, 20 * cs.interval_us);
    cs.rt = opt.rt;
    cs.priority = opt.priority;
    cs.cpu = opt.cpu;
    ct = loopbench::run_cyclictest(cs);
  } else {
    ct.error = "--no-cyclictest";
  }

  platform::RealtimeConfig rc;
  rc.sched_fifo = opt.rt;
  rc.lock_memory = opt.rt;
  rc.priority = opt.priority;
  rc.cpu = opt.cpu;
  const platform::RealtimeReport rt = platform::setup_realtime(rc);

  platform::MonotonicTimeSource time;
  platform::LoopConfig lc;
  lc.period_ns = period_ns;
  lc.max_ticks = ticks;
  lc.first_release_delay_ns = period_ns;
  lc.prepare_lead_ns = static_cast<std::uint64_t>(std::llround(opt.prepare_lead_us * 1e3));
  platform::PeriodicLoop loop(time, lc);

  const std::size_t allocations_before = platform::allocation_count();
  const platform::LoopExit exit = loop.run(*tick, platform::shutdown_flag());
  const std::size_t allocations = platform::allocation_count() - allocations_before;
  platform::release_cpu_dma_latency();

  const platform::LoopStatsSnapshot stats = loop.statistics().snapshot();
  if (opt.json) {
    print_json(opt, rt, stats, ct, allocations, *tick);
  } else {
    print_table(opt, rt, stats, ct, allocations, *tick);
  }
  if (exit == platform::LoopExit::kSleepFailed) {
    std::fprintf(stderr, "boomrt-loopbench: clock_nanosleep failed (errno %d)\n", time.last_errno());
    return 1;
  }
  if (exit == platform::LoopExit::kShutdownRequested) {
    std::fprintf(stderr, "boomrt-loopbench: stopped by signal %d after %llu ticks\n",
                 platform::shutdown_signal_number(), static_cast<unsigned long long>(stats.ticks));
  }
  // A checksum nobody reads would let the compiler drop the dynamics.
  return std::isfinite(tick->checksum()) ? 0 : 1;
}
