// The loop's hot path allocates nothing: 100,000 fake-clock ticks under an
// AllocationScope with a varying tick, and 20,000 with the loop benchmark's full tick
// (the ECU node: CAN decode and E2E, the executive, encode -> in-process bus -> back).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "alloc_counter.hpp"
#include "boomrt/platform/periodic_loop.hpp"
#include "fake_time_source.hpp"
#include "synthetic_tick.hpp"
#include "shipped_machines.hpp"

namespace boomrt::platform {
namespace {

constexpr std::uint64_t kTicks = 100'000;
// The full synthetic tick is ~0.7 ms per tick under ASan in Debug: 20 s of 1 kHz
// (every alive counter value many times over) keeps that stage reasonable.
constexpr std::uint64_t kSyntheticTicks = 20'000;

class VaryingTick final : public Tick {
 public:
  explicit VaryingTick(test::FakeTimeSource& t) : time_(t) {}
  TickStatus tick(std::uint64_t now_us, std::uint64_t) noexcept override {
    // Compute times from 1 us to ~1.3 ms so every histogram region and overruns occur.
    state_ = state_ * 6364136223846793005ULL + 1442695040888963407ULL;
    time_.advance(1000 + (state_ >> 33) % 1'300'000);
    last_us_ = now_us;
    return TickStatus::kOk;
  }

 private:
  test::FakeTimeSource& time_;
  std::uint64_t state_ = 1;
  std::uint64_t last_us_ = 0;
};

TEST(LoopNoAllocation, HundredThousandTicksWithOverruns) {
  test::FakeTimeSource time;
  time.set_latency(7'000);
  VaryingTick tick(time);
  LoopConfig c;
  c.max_ticks = kTicks;
  PeriodicLoop loop(time, c);
  std::atomic<bool> stop{false};
  std::size_t allocations = 0;
  {
    test::AllocationScope scope;
    EXPECT_EQ(loop.run(tick, stop), LoopExit::kTickLimit);
    const LoopStatsSnapshot s = loop.statistics().snapshot();  // telemetry read: no allocation either
    EXPECT_EQ(s.ticks, kTicks);
    allocations = scope.allocations();
  }
  EXPECT_EQ(allocations, 0U);
  EXPECT_GT(loop.statistics().overruns(), 0U);  // the run did exercise the skip path
}

// kSyntheticTicks of the synthetic tick with `workload` on a fake clock, counting
// the heap allocations the loop makes and its degraded ticks.
std::unique_ptr<loopbench::SyntheticTick> run_synthetic(loopbench::Workload workload, std::size_t& allocations,
                                                        std::uint64_t& degraded_ticks) {
  const config::MachineConfig<5> machine = test::default_machine();
  auto tick = std::make_unique<loopbench::SyntheticTick>();
  std::string error;
  if (!tick->init(machine, 1e-3, error, workload)) {
    ADD_FAILURE() << error;
    return nullptr;
  }
  test::FakeTimeSource time;
  LoopConfig c;
  c.max_ticks = kSyntheticTicks;
  PeriodicLoop loop(time, c);
  std::atomic<bool> stop{false};
  {
    test::AllocationScope scope;
    EXPECT_EQ(loop.run(*tick, stop), LoopExit::kTickLimit);
    allocations = scope.allocations();
  }
  degraded_ticks = loop.statistics().snapshot().ticks_degraded;
  return tick;
}

TEST(LoopNoAllocation, TwentyThousandSyntheticTicks) {
  std::size_t allocations = 0;
  std::uint64_t degraded_ticks = 0;
  const auto tick = run_synthetic(loopbench::Workload::kSteady, allocations, degraded_ticks);
  ASSERT_NE(tick, nullptr);
  EXPECT_EQ(allocations, 0U);
  const loopbench::SyntheticTickCounters& k = tick->counters();
  EXPECT_EQ(k.ticks, kSyntheticTicks);
  EXPECT_EQ(k.samples_decoded, kSyntheticTicks);  // every sample crossed the bus and passed E2E
  EXPECT_EQ(k.wrenches_decoded, kSyntheticTicks / 10);  // CgWrench at 100 Hz
  // The operator's set points: one every 100 ms, a new target every 5 s; the first
  // arrives in INIT and is refused, the three after it are accepted in RUN.
  EXPECT_EQ(k.set_points_sent, kSyntheticTicks / 100);
  EXPECT_EQ(tick->node().output().counters.set_points_refused, 1U);
  EXPECT_EQ(tick->node().output().counters.set_points_accepted, 3U);
  EXPECT_EQ(tick->node().output().fault.state, control::SystemState::kRun);
  EXPECT_EQ(tick->node().counters().frames_rejected, 0U);
  EXPECT_EQ(k.position_mismatches, 0U);
  EXPECT_EQ(k.wrench_mismatches, 0U);
  EXPECT_EQ(k.send_failures, 0U);
  EXPECT_EQ(degraded_ticks, 0U);
}

// A tip move in the loop (the steady workload, whose set point stays at rest for the
// first 5 s): asked for 1 s in, it searches, checks its path and issues its waypoint
// within the next 3.9 s, and no tick of it allocates.
TEST(LoopNoAllocation, ATipMoveSearchesPlansAndMovesWithoutAllocating) {
  const config::MachineConfig<5> machine = test::default_machine();
  auto tick = std::make_unique<loopbench::SyntheticTick>();
  std::string error;
  ASSERT_TRUE(tick->init(machine, 1e-3, error, loopbench::Workload::kSteady)) << error;
  test::FakeTimeSource time;
  LoopConfig before;
  before.max_ticks = 1000;
  LoopConfig after;
  after.max_ticks = 3900;
  PeriodicLoop first(time, before);
  PeriodicLoop second(time, after);
  std::atomic<bool> stop{false};
  std::size_t allocations = 0;
  {
    test::AllocationScope scope;
    EXPECT_EQ(first.run(*tick, stop), LoopExit::kTickLimit);
    ASSERT_EQ(tick->node().output().fault.state, control::SystemState::kRun);
    // 5.5 m from the turntable's axis, 6.5 m above the ground, in 2 s.
    const Vec3<double> mount = machine.boom.mount.position_m;
    const Vec3<double> target(mount.x() + 5.5 * std::cos(0.3), mount.y() + 5.5 * std::sin(0.3),
                              6.5 - machine.truck.cg_height_m);
    tick->request_tip(ecu::TipMoveMode::kStable, target, 2.0);
    EXPECT_EQ(second.run(*tick, stop), LoopExit::kTickLimit);
    allocations = scope.allocations();
  }
  EXPECT_EQ(allocations, 0U);
  const ecu::TipMove<double, 5>& move = tick->node().tip_move();
  // Its waypoint under way (the sensor's trajectory is the workload's own, not the
  // reference: the loop's allocations are the point here, not the arrival).
  EXPECT_TRUE(move.report().state == ecu::TipMoveState::kMoving || move.report().state == ecu::TipMoveState::kArrived)
      << ecu::to_string(move.report().state) << " " << ecu::to_string(move.report().refusal);
  EXPECT_GT(move.counters().units, static_cast<std::uint32_t>(move.search().steps_total()));
  EXPECT_GE(move.counters().waypoints_issued, 1U);
  EXPECT_GT(tick->compute_by_path(ecu::TickPathClass::kTip).count(), 0U);
  EXPECT_EQ(tick->node().output().fault.state, control::SystemState::kRun);
}

// The mixed workload (set points mid-move, samples withheld) takes the costly paths
// and still never allocates: replans searched, HOLD entered and left, joints
// re-seeded, and each tick counted under one path class.
TEST(LoopNoAllocation, MixedWorkloadTakesTheCostlyPathsWithoutAllocating) {
  std::size_t allocations = 0;
  std::uint64_t degraded_ticks = 0;
  const auto tick = run_synthetic(loopbench::Workload::kMixed, allocations, degraded_ticks);
  ASSERT_NE(tick, nullptr);
  EXPECT_EQ(allocations, 0U);
  const loopbench::SyntheticTickCounters& k = tick->counters();
  // 25 samples withheld every 2 s from tick 500: 10 gaps in 20 s.
  EXPECT_EQ(k.samples_withheld, 250U);
  EXPECT_EQ(k.samples_decoded + k.samples_withheld, kSyntheticTicks);
  EXPECT_EQ(k.samples_missing, 0U);
  std::uint64_t classified = 0;
  for (int cls = 0; cls < ecu::kTickPathClasses; ++cls) {
    classified += tick->compute_by_path(static_cast<ecu::TickPathClass>(cls)).count();
  }
  EXPECT_EQ(classified, kSyntheticTicks);
  EXPECT_GT(tick->compute_by_path(ecu::TickPathClass::kReplan).count(), 0U);
  EXPECT_GT(tick->compute_by_path(ecu::TickPathClass::kTransition).count(), 0U);
  EXPECT_GT(tick->compute_by_path(ecu::TickPathClass::kInputFault).count(), 0U);
  EXPECT_GT(tick->node().executive().estimator_counters().reacquired, 0U);
  EXPECT_EQ(tick->node().counters().frames_rejected, 0U);
  EXPECT_EQ(degraded_ticks, 0U);  // withheld samples are not losses
}

}  // namespace
}  // namespace boomrt::platform
