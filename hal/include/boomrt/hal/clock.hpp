#pragma once
// Time as a HAL service (as in ArduPilot's AP_HAL): the controller asks the clock,
// so the simulator can step it and a closed loop runs deterministically.
#include <cstdint>

namespace boomrt::hal {

class Clock {
 public:
  virtual ~Clock() = default;
  // Monotonic microseconds since an arbitrary epoch; never goes backwards.
  virtual std::uint64_t now_us() const noexcept = 0;

 protected:
  Clock() = default;
  Clock(const Clock&) = default;
  Clock& operator=(const Clock&) = default;
};

}  // namespace boomrt::hal
