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

Step step_at(Console& c, double t_s, bool running, Console::Output* output = nullptr) {
  Step s;
  Console::Output out;
  s.sent = c.step(kT0_us + static_cast<std::uint64_t>(t_s * 1e6 + 0.5), t_s, running, out);
  s.started = out.started;
  if (output != nullptr) *output = out;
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

// Decodes one TipSetPoint sample from the console's frames.
boomrt::can::TipSetPoint<double> decode_tip(const Console::Output& out) {
  using Message = boomrt::can::TipSetPointMessage<double>;
  EXPECT_EQ(out.count, Message::kSpec.frames);
  boomrt::can::TipSetPoint<double> v;
  for (std::size_t k = 0; k < out.count; ++k) {
    boomrt::can::FrameInfo info;
    EXPECT_EQ(boomrt::can::decode<Message>(out.frames[k], boomrt::can::CanAddressing{}, v, info),
              boomrt::can::DecodeStatus::kOk);
  }
  return v;
}

TEST(OperatorConsole, TipEntriesGoOutAsTipSetPointsWithANewSequenceEach) {
  using boomrt::cli::SetPointKind;
  std::vector<ScenarioSetPoint> sps(3);
  sps[0] = {0.1, {}, 4.0, SetPointKind::kTipNearest, {-1.2, 5.0, 7.0}};
  sps[1] = {1.0, {}, 3.0, SetPointKind::kRebalance, {}};
  sps[2] = {2.0, {0.5, 0.2, 0.0, 0.0}, 0.0};
  Console c;
  c.configure(sps, boomrt::can::CanAddressing{});
  Console::Output out;
  ASSERT_TRUE(step_at(c, 0.1, true, &out).sent);
  ASSERT_TRUE(out.tip_started);
  EXPECT_EQ(*out.tip_started, 0U);
  EXPECT_FALSE(out.started);
  auto v = decode_tip(out);
  EXPECT_EQ(v.mode, boomrt::can::TipMode::kNearest);
  EXPECT_NEAR(v.tip_truck_m[1], 5.0, 1e-5);
  EXPECT_NEAR(v.tip_truck_m[2], 7.0, 1e-5);
  EXPECT_NEAR(v.move_time_s, 4.0, 1e-3);
  EXPECT_EQ(v.sequence, 1U);
  ASSERT_TRUE(step_at(c, 0.2, true, &out).sent);  // repeated at 10 Hz, the same sequence
  EXPECT_FALSE(out.tip_started);
  EXPECT_EQ(decode_tip(out).sequence, 1U);
  ASSERT_TRUE(step_at(c, 1.0, true, &out).sent);
  ASSERT_TRUE(out.tip_started);
  v = decode_tip(out);
  EXPECT_EQ(v.mode, boomrt::can::TipMode::kRebalance);
  EXPECT_EQ(v.sequence, 2U);
  EXPECT_EQ(c.tip_sequence(), 2U);
  ASSERT_TRUE(step_at(c, 2.0, true, &out).sent);  // a joint set point takes over the console
  ASSERT_TRUE(out.started);
  EXPECT_EQ(out.count, Console::Set::SetPoint::kSpec.frames);
  EXPECT_EQ(c.tip_set_points_sent(), 3U);
  EXPECT_EQ(c.set_points_sent(), 1U);
}

}  // namespace
