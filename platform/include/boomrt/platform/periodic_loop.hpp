#pragma once
// The absolute-deadline periodic loop: sleep to the release, run the tick, record
// its timing, move to the next release on the grid (next += period; missed releases
// counted and skipped). Everything is allocated before run(); run() itself makes no
// allocation and no system call other than the time source's.
#include <atomic>
#include <cstdint>

#include "boomrt/platform/deadline_schedule.hpp"
#include "boomrt/platform/loop_statistics.hpp"
#include "boomrt/platform/tick.hpp"
#include "boomrt/platform/time_source.hpp"

namespace boomrt::platform {

struct LoopConfig {
  std::uint64_t period_ns = 1'000'000;   // 1 kHz
  std::uint64_t max_ticks = 0;           // 0: until stopped
  // The first release is this long after run() is called (one period by default),
  // so the set-up's page faults and cache misses are not charged to tick 0.
  std::uint64_t first_release_delay_ns = 1'000'000;
  // Prepare ahead (default 0: off): sleep to this long before each release, call
  // Tick::prepare(), then spin on the clock to the release and run the tick there.
  // The releases and deadlines stay on the grid (next += period); the tick's
  // compute time is measured from the release. Costs the prepare plus the spin in
  // CPU time every period. Must be < period_ns (else it is ignored).
  std::uint64_t prepare_lead_ns = 0;
};

enum class LoopExit : std::uint8_t {
  kShutdownRequested = 0,  // the stop flag was set (SIGINT/SIGTERM): the running tick finished
  kTickLimit,              // max_ticks ticks have run
  kTickStopped,            // a tick returned TickStatus::kStop
  kSleepFailed,            // the time source's sleep failed (not EINTR): see the source
  kInvalidConfig,          // period_ns == 0
};

const char* to_string(LoopExit exit) noexcept;

class PeriodicLoop {
 public:
  PeriodicLoop(TimeSource& time, const LoopConfig& config) noexcept
      : time_(time), config_(config), schedule_(config.period_ns) {}

  // Runs until stop is set, the tick limit, a kStop tick or a sleep failure. The
  // flag is read before every sleep and after every interrupted one.
  LoopExit run(Tick& tick, const std::atomic<bool>& stop) noexcept;

  const LoopStatistics& statistics() const noexcept { return stats_; }
  const DeadlineSchedule& schedule() const noexcept { return schedule_; }
  const LoopConfig& config() const noexcept { return config_; }

 private:
  TimeSource& time_;
  LoopConfig config_;
  DeadlineSchedule schedule_;
  LoopStatistics stats_{};
};

}  // namespace boomrt::platform
