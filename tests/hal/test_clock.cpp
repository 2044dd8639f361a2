#include <gtest/gtest.h>
#include <time.h>

#include "boomrt/hal/monotonic_clock.hpp"
#include "boomrt/hal/simulated_clock.hpp"

namespace {
using boomrt::hal::MonotonicClock;
using boomrt::hal::SimulatedClock;

std::uint64_t raw_monotonic_us() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1000000ULL + static_cast<std::uint64_t>(ts.tv_nsec) / 1000ULL;
}

TEST(SimulatedClock, StepsOnlyWhenTold) {
  SimulatedClock clock(1000);
  EXPECT_EQ(clock.now_us(), 1000U);
  EXPECT_EQ(clock.now_us(), 1000U);
  clock.advance_us(250);
  EXPECT_EQ(clock.now_us(), 1250U);
  for (int i = 0; i < 1000; ++i) clock.advance_us(1000);
  EXPECT_EQ(clock.now_us(), 1250U + 1000000U);
}

TEST(SimulatedClock, RefusesToGoBackwards) {
  SimulatedClock clock(5000);
  EXPECT_FALSE(clock.set_us(4999));
  EXPECT_EQ(clock.now_us(), 5000U);
  EXPECT_TRUE(clock.set_us(5000));
  EXPECT_TRUE(clock.set_us(9000));
  EXPECT_EQ(clock.now_us(), 9000U);
}

TEST(MonotonicClock, AgreesWithClockGettimeAndNeverDecreases) {
  const MonotonicClock clock;
  const boomrt::hal::Clock& as_interface = clock;
  std::uint64_t previous = 0;
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t before = raw_monotonic_us();
    const std::uint64_t t = as_interface.now_us();
    const std::uint64_t after = raw_monotonic_us();
    ASSERT_LE(before, t);
    ASSERT_LE(t, after);
    ASSERT_GE(t, previous);
    previous = t;
  }
}
}  // namespace
