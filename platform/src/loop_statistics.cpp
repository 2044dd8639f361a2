#include "boomrt/platform/loop_statistics.hpp"

namespace boomrt::platform {

void LoopStatistics::reset(std::uint64_t period_ns) noexcept {
  wake_latency_.reset();
  compute_.reset();
  period_ns_ = period_ns;
  ticks_ = overruns_ = overrun_ticks_ = max_skipped_ = early_wakeups_ = 0;
  degraded_ = failed_ = sleep_interruptions_ = 0;
  worst_latency_tick_ = worst_latency_ns_ = worst_compute_tick_ = worst_compute_ns_ = 0;
  prepares_ = late_prepares_ = prepare_total_ns_ = prepare_max_ns_ = 0;
}

void LoopStatistics::record_tick(std::uint64_t sleep_target_ns, std::uint64_t wake_ns, std::uint64_t start_ns,
                                 std::uint64_t end_ns, std::uint32_t skipped, TickStatus status) noexcept {
  std::uint64_t latency_ns = 0;
  if (wake_ns >= sleep_target_ns) {
    latency_ns = wake_ns - sleep_target_ns;
  } else {
    ++early_wakeups_;
  }
  const std::uint64_t compute_ns = end_ns >= start_ns ? end_ns - start_ns : 0;
  wake_latency_.record(latency_ns);
  compute_.record(compute_ns);
  if (latency_ns > worst_latency_ns_ || ticks_ == 0) {
    worst_latency_ns_ = latency_ns;
    worst_latency_tick_ = ticks_;
  }
  if (compute_ns > worst_compute_ns_ || ticks_ == 0) {
    worst_compute_ns_ = compute_ns;
    worst_compute_tick_ = ticks_;
  }
  if (skipped > 0) {
    overruns_ += skipped;
    ++overrun_ticks_;
    if (skipped > max_skipped_) max_skipped_ = skipped;
  }
  if (status == TickStatus::kDegraded) ++degraded_;
  if (status == TickStatus::kError) ++failed_;
  ++ticks_;
}

LoopStatsSnapshot LoopStatistics::snapshot() const noexcept {
  LoopStatsSnapshot s;
  s.period_ns = period_ns_;
  s.ticks = ticks_;
  s.overruns = overruns_;
  s.overrun_ticks = overrun_ticks_;
  s.max_skipped_in_one_tick = max_skipped_;
  s.early_wakeups = early_wakeups_;
  s.ticks_degraded = degraded_;
  s.ticks_failed = failed_;
  s.sleep_interruptions = sleep_interruptions_;
  s.worst_latency_tick = worst_latency_tick_;
  s.worst_compute_tick = worst_compute_tick_;
  s.prepares = prepares_;
  s.late_prepares = late_prepares_;
  s.prepare_mean_us = prepares_ > 0 ? 1e-3 * static_cast<double>(prepare_total_ns_) / static_cast<double>(prepares_) : 0;
  s.prepare_max_us = 1e-3 * static_cast<double>(prepare_max_ns_);
  s.wake_latency = wake_latency_.summary_us();
  s.compute = compute_.summary_us();
  return s;
}

}  // namespace boomrt::platform
