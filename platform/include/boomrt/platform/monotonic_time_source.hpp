#pragma once
// CLOCK_MONOTONIC with clock_nanosleep(TIMER_ABSTIME): absolute sleeps, so the
// time spent computing and waking never accumulates into drift.
#include <cstdint>

#include "boomrt/platform/time_source.hpp"

namespace boomrt::platform {

class MonotonicTimeSource final : public TimeSource {
 public:
  MonotonicTimeSource() = default;
  std::uint64_t now_ns() noexcept override;
  SleepStatus sleep_until_ns(std::uint64_t wake_ns) noexcept override;
  int last_errno() const noexcept { return last_errno_; }

 private:
  int last_errno_ = 0;
};

}  // namespace boomrt::platform
