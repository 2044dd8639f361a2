#include "boomrt/platform/monotonic_time_source.hpp"

#include <cerrno>
#include <ctime>

namespace boomrt::platform {

std::uint64_t MonotonicTimeSource::now_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1'000'000'000ULL + static_cast<std::uint64_t>(ts.tv_nsec);
}

SleepStatus MonotonicTimeSource::sleep_until_ns(std::uint64_t wake_ns) noexcept {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(wake_ns / 1'000'000'000ULL);
  ts.tv_nsec = static_cast<long>(wake_ns % 1'000'000'000ULL);
  // clock_nanosleep returns the error number itself (it does not set errno).
  const int rc = clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
  if (rc == 0) return SleepStatus::kOk;
  last_errno_ = rc;
  return rc == EINTR ? SleepStatus::kInterrupted : SleepStatus::kError;
}

}  // namespace boomrt::platform
