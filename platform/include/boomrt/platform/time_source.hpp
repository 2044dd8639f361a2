#pragma once
// The loop's notion of time, injected so that tests drive the timer with a fake
// clock deterministically. Nanoseconds: compute times of a few microseconds need
// sub-microsecond resolution; the Tick interface is in microseconds.
#include <cstdint>

namespace boomrt::platform {

enum class SleepStatus : std::uint8_t {
  kOk = 0,        // the absolute time has been reached
  kInterrupted,   // a signal arrived first (EINTR): check the shutdown flag, sleep again
  kError,         // the sleep call failed for another reason
};

class TimeSource {
 public:
  virtual ~TimeSource() = default;
  TimeSource(const TimeSource&) = delete;
  TimeSource& operator=(const TimeSource&) = delete;

  // Monotonic nanoseconds since an arbitrary epoch.
  virtual std::uint64_t now_ns() noexcept = 0;
  // Sleeps until the absolute time wake_ns (returns at once when it has passed).
  virtual SleepStatus sleep_until_ns(std::uint64_t wake_ns) noexcept = 0;
  // Busy-waits until the absolute time wake_ns (for the last microseconds before a
  // release, after Tick::prepare()); a fake clock jumps instead.
  virtual void spin_until_ns(std::uint64_t wake_ns) noexcept {
    while (now_ns() < wake_ns) {
    }
  }

 protected:
  TimeSource() = default;
};

}  // namespace boomrt::platform
