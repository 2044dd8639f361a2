// SIGINT/SIGTERM set the shutdown flag; the loop finishes the running tick and returns.
#include <gtest/gtest.h>

#include <csignal>

#include "boomrt/platform/periodic_loop.hpp"
#include "boomrt/platform/shutdown_signal.hpp"
#include "fake_time_source.hpp"

namespace boomrt::platform {
namespace {

TEST(ShutdownSignal, SigtermAndSigintSetTheFlagAndTheNumber) {
  clear_shutdown_request();
  ASSERT_TRUE(install_shutdown_handlers());
  EXPECT_FALSE(shutdown_requested());
  ASSERT_EQ(std::raise(SIGTERM), 0);
  EXPECT_TRUE(shutdown_requested());
  EXPECT_TRUE(shutdown_flag().load());
  EXPECT_EQ(shutdown_signal_number(), SIGTERM);

  clear_shutdown_request();
  EXPECT_FALSE(shutdown_requested());
  EXPECT_EQ(shutdown_signal_number(), 0);
  ASSERT_TRUE(install_shutdown_handlers());  // SA_RESETHAND: one signal per installation
  ASSERT_EQ(std::raise(SIGINT), 0);
  EXPECT_TRUE(shutdown_requested());
  EXPECT_EQ(shutdown_signal_number(), SIGINT);
  clear_shutdown_request();
}

// Raises SIGINT from inside tick 3, as if Ctrl-C came during it.
class SignallingTick final : public Tick {
 public:
  explicit SignallingTick(test::FakeTimeSource& t) : time_(t) {}
  TickStatus tick(std::uint64_t, std::uint64_t) noexcept override {
    if (ticks == 3) std::raise(SIGINT);
    ++ticks;
    time_.advance(50'000);
    return TickStatus::kOk;
  }
  int ticks = 0;

 private:
  test::FakeTimeSource& time_;
};

TEST(ShutdownSignal, LoopFinishesTheTickInWhichTheSignalCameAndReturns) {
  clear_shutdown_request();
  ASSERT_TRUE(install_shutdown_handlers());
  test::FakeTimeSource time;
  SignallingTick tick(time);
  LoopConfig c;
  c.period_ns = 1'000'000;
  c.max_ticks = 100;
  PeriodicLoop loop(time, c);
  EXPECT_EQ(loop.run(tick, shutdown_flag()), LoopExit::kShutdownRequested);
  EXPECT_EQ(tick.ticks, 4);  // tick 3 completed, no tick 4
  EXPECT_EQ(loop.statistics().ticks(), 4U);
  clear_shutdown_request();
}

}  // namespace
}  // namespace boomrt::platform
