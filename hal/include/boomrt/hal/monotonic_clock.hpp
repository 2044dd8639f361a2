#pragma once
// Linux CLOCK_MONOTONIC in microseconds: the clock of the real ECU and of SocketCAN
// receive timestamps (which the backend converts to this timebase).
#include <cstdint>

#include "boomrt/hal/clock.hpp"

namespace boomrt::hal {

class MonotonicClock final : public Clock {
 public:
  std::uint64_t now_us() const noexcept override;
};

}  // namespace boomrt::hal
