#include "boomrt/sim/ecu_release_schedule.hpp"

#include <algorithm>
#include <cmath>

namespace boomrt::cli {

void EcuReleaseSchedule::start(const EcuTiming& timing, std::uint64_t t0_us, std::uint64_t period_us) {
  timing_ = timing;
  t0_us_ = t0_us;
  period_us_ = period_us;
  rng_.seed(timing.seed);
  release_ = 0;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  next_tick_us_ =
      static_cast<std::uint64_t>(std::llround(static_cast<double>(t0_us) + timing.phase_us + timing.jitter_us * u(rng_)));
}

std::uint32_t EcuReleaseSchedule::advance() {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uint32_t skipped = 0;
  ++release_;
  for (int k = 0; k < 8 && u(rng_) < timing_.skip_rate; ++k) {
    ++release_;
    ++skipped;
    ++skipped_releases_;
  }
  const double release_us = static_cast<double>(t0_us_ + release_ * period_us_) + timing_.phase_us;
  const auto wake_us = static_cast<std::uint64_t>(std::llround(release_us + timing_.jitter_us * u(rng_)));
  next_tick_us_ = std::max(wake_us, next_tick_us_ + 1);
  return skipped;
}

}  // namespace boomrt::cli
