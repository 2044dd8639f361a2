#include "boomrt/platform/stats_report.hpp"

namespace boomrt::platform {

namespace {
void row(std::FILE* out, const char* name, const DistributionSummary& s) {
  std::fprintf(out, "  %-16s %9.2f %9.2f %9.2f %9.2f %9.2f %9.2f\n", name, s.min_us, s.mean_us, s.p50_us,
               s.p99_us, s.p999_us, s.max_us);
}
}  // namespace

void print_loop_report(std::FILE* out, const LoopStatsSnapshot& s) noexcept {
  if (out == nullptr) return;
  std::fprintf(out, "loop: %llu ticks at %.1f Hz, %llu overruns (skipped releases) in %llu ticks, "
               "worst %llu in one tick; %llu degraded, %llu failed ticks\n",
               static_cast<unsigned long long>(s.ticks),
               s.period_ns > 0 ? 1e9 / static_cast<double>(s.period_ns) : 0.0,
               static_cast<unsigned long long>(s.overruns), static_cast<unsigned long long>(s.overrun_ticks),
               static_cast<unsigned long long>(s.max_skipped_in_one_tick),
               static_cast<unsigned long long>(s.ticks_degraded), static_cast<unsigned long long>(s.ticks_failed));
  std::fprintf(out, "  %-16s %9s %9s %9s %9s %9s %9s   [us; bins %.2f %% wide]\n", "", "min", "mean", "p50",
               "p99", "p99.9", "max", 100.0 * s.histogram_resolution);
  row(out, "wake latency", s.wake_latency);
  row(out, "compute", s.compute);
}

void write_summary_json(std::FILE* out, const DistributionSummary& s) noexcept {
  if (out == nullptr) return;
  std::fprintf(out, "{\"min\": %.3f, \"mean\": %.3f, \"p50\": %.3f, \"p99\": %.3f, \"p999\": %.3f, \"max\": %.3f}",
               s.min_us, s.mean_us, s.p50_us, s.p99_us, s.p999_us, s.max_us);
}

}  // namespace boomrt::platform
