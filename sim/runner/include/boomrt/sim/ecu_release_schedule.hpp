#pragma once
// When the lockstep ECU ticks as a loop of its own (EcuTiming): its releases phase_us
// after each plant period starts, each woken a seeded uniform [0, jitter_us] late, some
// skipped with probability skip_rate (at most 8 in a row: a bounded stall). Same seed,
// same ticks.
#include <cstdint>
#include <random>

#include "boomrt/sim/sim_options.hpp"

namespace boomrt::cli {

class EcuReleaseSchedule {
 public:
  // The first tick: release 0 of the period that starts at t0_us.
  void start(const EcuTiming& timing, std::uint64_t t0_us, std::uint64_t period_us);
  // Moves to the next release that is not skipped; returns how many were skipped
  // on the way (the overruns the next tick reports).
  std::uint32_t advance();

  std::uint64_t next_tick_us() const { return next_tick_us_; }
  std::uint64_t skipped_releases() const { return skipped_releases_; }

 private:
  EcuTiming timing_{};
  std::uint64_t t0_us_ = 0;
  std::uint64_t period_us_ = 1000;
  std::mt19937_64 rng_{1};
  std::uint64_t release_ = 0;  // index of the next release
  std::uint64_t next_tick_us_ = 0;
  std::uint64_t skipped_releases_ = 0;
};

}  // namespace boomrt::cli
