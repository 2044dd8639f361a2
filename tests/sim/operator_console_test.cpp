// The operator's console of a simulation run: a set point waits for the ECU's RUN,
// goes out at once, and is repeated at 10 Hz.
#include <cstdint>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "boomrt/sim/operator_console.hpp"

namespace {

using boomrt::cli::OperatorConsole;
using boomrt::cli::ScenarioSetPoint;
using Console = OperatorConsole<4>;
using Vec = Console::Vec;

constexpr std::uint64_t kT0_us = 1'000'000;

struct Step {
  bool sent = false;
  std::optional<Vec> started;
};

Step step_at(Console& c, double t_s, bool running) {
  Step s;
  Console::Frames frames{};
  s.sent = c.step(kT0_us + static_cast<std::uint64_t>(t_s * 1e6 + 0.5), t_s, running, s.started, frames);
  return s;
}

const std::vector<ScenarioSetPoint> kSetPoints = {{0.1, {0.5, 0.2, 0.0, 0.0}, 1.0}, {1.0, {1.0, 0.2, 0.0, 0.0}, 0.0}};

TEST(OperatorConsole, ADueSetPointWaitsUntilTheEcuRuns) {
  Console c;
  c.configure(kSetPoints, boomrt::can::CanAddressing{});
  EXPECT_FALSE(step_at(c, 0.0, true).sent);  // not due yet
  const Step waiting = step_at(c, 0.2, false);
  EXPECT_FALSE(waiting.sent);
  EXPECT_FALSE(waiting.started);
  const Step first = step_at(c, 0.3, true);
  EXPECT_TRUE(first.sent);
  ASSERT_TRUE(first.started);
  EXPECT_DOUBLE_EQ((*first.started)[0], 0.5);
  EXPECT_EQ(c.set_points_sent(), 1U);
}

TEST(OperatorConsole, RepeatsItsSetPointAt10HzAndSendsANewOneAtOnce) {
  Console c;
  c.configure(kSetPoints, boomrt::can::CanAddressing{});
  ASSERT_TRUE(step_at(c, 0.1, true).sent);
  EXPECT_FALSE(step_at(c, 0.15, true).sent);
  const Step repeat = step_at(c, 0.2, true);
  EXPECT_TRUE(repeat.sent);
  EXPECT_FALSE(repeat.started);  // the same set point again
  const Step next = step_at(c, 1.0, true);
  EXPECT_TRUE(next.sent);
  ASSERT_TRUE(next.started);
  EXPECT_DOUBLE_EQ((*next.started)[0], 1.0);
  EXPECT_FALSE(step_at(c, 1.001, false).sent);  // 1 ms later: no repeat yet
  EXPECT_EQ(c.set_points_sent(), 3U);
}

}  // namespace
