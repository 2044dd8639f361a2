#include "boomrt/hal/monotonic_clock.hpp"

#include <time.h>

namespace boomrt::hal {

std::uint64_t MonotonicClock::now_us() const noexcept {
  timespec ts{};
  // CLOCK_MONOTONIC cannot fail with a valid pointer; it never jumps with NTP steps.
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1'000'000ULL +
         static_cast<std::uint64_t>(ts.tv_nsec) / 1'000ULL;
}

}  // namespace boomrt::hal
