// When the lockstep ECU ticks as a loop of its own (--ecu-phase-us and friends):
// its releases, their seeded jitter and skips.
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "boomrt/sim/ecu_release_schedule.hpp"

namespace {

using boomrt::cli::EcuReleaseSchedule;
using boomrt::cli::EcuTiming;

constexpr std::uint64_t kT0_us = 1'000'000;
constexpr std::uint64_t kPeriod_us = 1000;

std::vector<std::uint64_t> ticks(const EcuTiming& timing, int n) {
  EcuReleaseSchedule s;
  s.start(timing, kT0_us, kPeriod_us);
  std::vector<std::uint64_t> out{s.next_tick_us()};
  for (int i = 1; i < n; ++i) {
    s.advance();
    out.push_back(s.next_tick_us());
  }
  return out;
}

TEST(EcuReleaseSchedule, WithoutJitterEachTickComesThePhaseAfterItsPeriodStarts) {
  EcuTiming t;
  t.phase_us = 300;
  const std::vector<std::uint64_t> at = ticks(t, 5);
  for (std::size_t k = 0; k < at.size(); ++k) EXPECT_EQ(at[k], kT0_us + k * kPeriod_us + 300) << k;
}

TEST(EcuReleaseSchedule, TheSameSeedGivesTheSameTicksAndAnotherSeedOthers) {
  EcuTiming t;
  t.phase_us = 200;
  t.jitter_us = 800;
  t.skip_rate = 0.1;
  t.seed = 5;
  const std::vector<std::uint64_t> a = ticks(t, 500);
  EXPECT_EQ(a, ticks(t, 500));
  t.seed = 6;
  EXPECT_NE(a, ticks(t, 500));
}

TEST(EcuReleaseSchedule, TicksMoveForwardEvenWhenJitterReachesTheNextRelease) {
  EcuTiming t;
  t.jitter_us = static_cast<double>(kPeriod_us);
  const std::vector<std::uint64_t> at = ticks(t, 2000);
  for (std::size_t k = 1; k < at.size(); ++k) ASSERT_GT(at[k], at[k - 1]) << k;
}

TEST(EcuReleaseSchedule, AtMostEightReleasesInARowAreSkippedAndEachIsCounted) {
  EcuTiming t;
  t.phase_us = 100;
  t.skip_rate = 1.0;  // every draw skips: only the bound ends the stall
  EcuReleaseSchedule s;
  s.start(t, kT0_us, kPeriod_us);
  EXPECT_EQ(s.advance(), 8U);
  EXPECT_EQ(s.next_tick_us(), kT0_us + 9 * kPeriod_us + 100);
  EXPECT_EQ(s.advance(), 8U);
  EXPECT_EQ(s.skipped_releases(), 16U);
}

}  // namespace
