#pragma once
// Per-tick timing of the periodic loop: wake-up latency (actual wake - the sleep's
// target: the release, or the release - prepare lead), compute time (tick end -
// tick start), skipped deadlines, tick statuses and the prepare-ahead counters.
// Fixed size, no allocation after construction; snapshot() gives a plain struct
// for telemetry and the exit report.
#include <cstdint>

#include "boomrt/platform/duration_histogram.hpp"
#include "boomrt/platform/tick.hpp"

namespace boomrt::platform {

struct LoopStatsSnapshot {
  std::uint64_t period_ns = 0;
  std::uint64_t ticks = 0;            // ticks run
  std::uint64_t overruns = 0;         // releases skipped because a tick ended past its deadline
  std::uint64_t overrun_ticks = 0;    // ticks that ended past their deadline
  std::uint64_t max_skipped_in_one_tick = 0;
  std::uint64_t early_wakeups = 0;    // woke before the release (a broken sleeper): latency recorded as 0
  std::uint64_t ticks_degraded = 0;
  std::uint64_t ticks_failed = 0;     // TickStatus::kError
  std::uint64_t sleep_interruptions = 0;  // EINTR while sleeping (signals)
  std::uint64_t worst_latency_tick = 0;   // index of the tick with the largest latency
  std::uint64_t worst_compute_tick = 0;
  std::uint64_t prepares = 0;         // Tick::prepare() calls (LoopConfig::prepare_lead_ns > 0)
  std::uint64_t late_prepares = 0;    // woke at or after the release: prepare skipped
  double prepare_mean_us = 0;
  double prepare_max_us = 0;
  double histogram_resolution = DurationHistogram::kRelativeResolution;
  DistributionSummary wake_latency{};
  DistributionSummary compute{};
};

class LoopStatistics {
 public:
  void reset(std::uint64_t period_ns) noexcept;
  // One tick: the sleep's target, the wake, the tick's start and end (ns), the
  // releases it skipped, its status. Without prepare ahead, target = release and
  // start = wake.
  void record_tick(std::uint64_t sleep_target_ns, std::uint64_t wake_ns, std::uint64_t start_ns,
                   std::uint64_t end_ns, std::uint32_t skipped, TickStatus status) noexcept;
  void record_prepare(std::uint64_t duration_ns) noexcept {
    ++prepares_;
    prepare_total_ns_ += duration_ns;
    if (duration_ns > prepare_max_ns_) prepare_max_ns_ = duration_ns;
  }
  void record_late_prepare() noexcept { ++late_prepares_; }
  void record_interruption() noexcept { ++sleep_interruptions_; }

  std::uint64_t ticks() const noexcept { return ticks_; }
  std::uint64_t overruns() const noexcept { return overruns_; }
  const DurationHistogram& wake_latency() const noexcept { return wake_latency_; }
  const DurationHistogram& compute() const noexcept { return compute_; }
  // Walks both histograms (3 percentiles x 2,304 bins each, some microseconds):
  // call it at telemetry rate, not every tick, and from the loop's own thread (from
  // inside a tick) or after run() returned -- there is no locking.
  LoopStatsSnapshot snapshot() const noexcept;

 private:
  DurationHistogram wake_latency_{};
  DurationHistogram compute_{};
  std::uint64_t period_ns_ = 0;
  std::uint64_t ticks_ = 0;
  std::uint64_t overruns_ = 0;
  std::uint64_t overrun_ticks_ = 0;
  std::uint64_t max_skipped_ = 0;
  std::uint64_t early_wakeups_ = 0;
  std::uint64_t degraded_ = 0;
  std::uint64_t failed_ = 0;
  std::uint64_t sleep_interruptions_ = 0;
  std::uint64_t worst_latency_tick_ = 0;
  std::uint64_t worst_latency_ns_ = 0;
  std::uint64_t worst_compute_tick_ = 0;
  std::uint64_t worst_compute_ns_ = 0;
  std::uint64_t prepares_ = 0;
  std::uint64_t late_prepares_ = 0;
  std::uint64_t prepare_total_ns_ = 0;
  std::uint64_t prepare_max_ns_ = 0;
};

}  // namespace boomrt::platform
