#pragma once
// A clock that moves only when told: lockstep simulation and unit tests step it by
// exactly one period, so runs are repeatable and faster than real time.
#include <cstdint>

#include "boomrt/hal/clock.hpp"

namespace boomrt::hal {

class SimulatedClock final : public Clock {
 public:
  explicit SimulatedClock(std::uint64_t start_us = 0) noexcept : now_us_(start_us) {}
  std::uint64_t now_us() const noexcept override { return now_us_; }
  void advance_us(std::uint64_t delta_us) noexcept { now_us_ += delta_us; }
  // Moves to an absolute time; a time in the past is ignored (returns false) so the
  // clock stays monotonic.
  bool set_us(std::uint64_t t_us) noexcept {
    if (t_us < now_us_) return false;
    now_us_ = t_us;
    return true;
  }

 private:
  std::uint64_t now_us_;
};

}  // namespace boomrt::hal
