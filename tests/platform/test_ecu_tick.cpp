// The ECU tick over the in-process bus: positions in, joint commands, CG wrench,
// heartbeat and status out, stale input reported, no allocation over 100,000 ticks.
// The published wrench is checked against statics (the boom's whole weight on the
// mount, nothing sideways), not against the code that computed it: on level ground,
// the truck without a tilt sensor ([sensors.tilt] present = false), so the ECU takes
// the ground as level and its ride model's lean as the only tilt.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "alloc_counter.hpp"
#include "boomrt/machine_file/executive_config.hpp"
#include "boomrt/machine_file/machine_config.hpp"
#include "boomrt/machine_file/tilt_sensor_config.hpp"
#include "boomrt/truck/build_truck.hpp"
#include "boomrt/hal/in_process_bus.hpp"
#include "boomrt/hal/message_filters.hpp"
#include "boomrt/platform/periodic_loop.hpp"
#include "ecu_tick.hpp"
#include "fake_time_source.hpp"
#include "synthetic_tick.hpp"
#include "shipped_machines.hpp"

namespace boomrt::ecu {
namespace {

class FixedClock final : public hal::Clock {
 public:
  std::uint64_t now_us() const noexcept override { return now; }
  std::uint64_t now = 0;
};

// The ECU's receive filter (the one boomrt-ecu installs) and a monitor that hears
// everything the ECU sends.
hal::CanFilterList ecu_filters(const can::CanAddressing& a) {
  hal::EcuReceiveConfig c;
  c.addressing = a;
  hal::CanFilterList l;
  EXPECT_TRUE((hal::ecu_receive_filters<double, kJoints>(c, l)));
  return l;
}

hal::CanFilterList monitor_filters(const can::CanAddressing& a) {
  hal::CanFilterList l;
  EXPECT_TRUE((hal::add_filters_for_sender<double, kJoints>(l, a, can::Sender::kEcu)));
  return l;
}

// The boom's sensor node and a telemetry monitor around the ECU tick, stepped by a
// wrapper tick that plays the sensor before the ECU and reads the bus after it.
struct Rig {
  FixedClock clock;
  hal::InProcessBus bus{clock};
  can::CanAddressing addressing{};
  hal::InProcessNode sensor{bus, hal::CanFilterList{}};
  hal::InProcessNode ecu_node{bus, ecu_filters(addressing)};
  hal::InProcessNode monitor{bus, monitor_filters(addressing)};
  can::RxDispatcher<double, kJoints> monitor_rx{};
  Model<double, kJoints> model{};
  truck::TruckModel<double> truck_model{};
  Node node{};
  std::unique_ptr<EcuTick> tick;
  double total_mass_kg = 0;
  double gravity = 0;

  bool init(std::string& error) {
    config::MachineConfig<kJoints> cfg = test::default_machine();
    config::ConfigError err;
    if (!config::build_model_from(cfg, model, err)) {
      error = err.to_string();
      return false;
    }
    cfg.control.executive.payload.estimate = false;  // the rig's boom side sends no JointEfforts
    truck::TruckField field = truck::TruckField::kNone;
    if (truck::build_truck(cfg.truck, truck_model, &field) != truck::BuildStatus::kOk) {
      error = truck::truck_field_key(field);
      return false;
    }
    ecu::TiltSensorSetup level_ground;
    level_ground.present = false;
    if (!node.set_tilt_sensor(level_ground)) {
      error = "tilt sensor setup refused";
      return false;
    }
    const ExecutiveConfigError e =
        node.configure(model, truck_model, config::executive_config_from(cfg, model, 1e-3), addressing, 0);
    if (e != ExecutiveConfigError::kOk) {
      error = to_string(e);
      return false;
    }
    for (const auto& j : cfg.boom.joints) total_mass_kg += j.body.mass_kg;
    total_mass_kg += cfg.boom.payload.mass_kg;
    gravity = cfg.boom.gravity_mps2;
    tick = std::make_unique<EcuTick>(ecu_node, node);
    monitor_rx.configure(addressing, can::RxConfig{}, 0);
    return true;
  }
};

class SensorThenEcu final : public platform::Tick {
 public:
  explicit SensorThenEcu(Rig& r) : rig_(r) {}
  platform::TickStatus tick(std::uint64_t now_us, std::uint64_t deadline_us) noexcept override {
    rig_.clock.now = now_us;
    if (sending) {
      can::JointPositions<double, kJoints> p;
      p.position_rad_or_m = {0.4, 0.5, 0.3, 0.6, -0.2};  // at rest
      std::array<can::Frame, Set::Positions::kSpec.frames> f{};
      can::encode_all<Set::Positions>(p, counter_, rig_.addressing, f);
      counter_ = can::next_alive_counter(counter_);
      for (const can::Frame& fr : f) rig_.sensor.send(fr);
    }
    ++n_;
    const platform::TickStatus s = rig_.tick->tick(now_us, deadline_us);
    std::size_t n = 0;
    rig_.monitor.receive(frames_, n);
    for (std::size_t i = 0; i < n; ++i) rig_.monitor_rx.dispatch(frames_[i], now_us);
    if (rig_.monitor_rx.cg_wrench().poll(now_us) == can::E2EStatus::kOk) ++wrenches;
    if (rig_.monitor_rx.ecu_heartbeat().poll(now_us) == can::E2EStatus::kOk) ++heartbeats;
    if (rig_.monitor_rx.controller_status().poll(now_us) == can::E2EStatus::kOk) ++statuses;
    if (rig_.monitor_rx.joint_commands().poll(now_us) == can::E2EStatus::kOk) ++commands;
    if (s == platform::TickStatus::kDegraded) ++degraded;
    return s;
  }
  bool sending = true;
  std::uint64_t wrenches = 0, heartbeats = 0, statuses = 0, commands = 0, degraded = 0;

 private:
  Rig& rig_;
  std::array<can::Frame, 16> frames_{};
  std::uint8_t counter_ = 0;
  std::uint64_t n_ = 0;
};

TEST(EcuTick, CommandsEveryTickAndPublishesTheStaticWrenchWithoutAllocating) {
  auto rig = std::make_unique<Rig>();
  std::string error;
  ASSERT_TRUE(rig->init(error)) << error;
  SensorThenEcu tick(*rig);
  test::FakeTimeSource time;
  platform::LoopConfig c;
  c.max_ticks = 100'000;  // 100 s of 1 kHz
  platform::PeriodicLoop loop(time, c);
  std::atomic<bool> stop{false};
  std::size_t allocations = 0;
  {
    test::AllocationScope scope;
    ASSERT_EQ(loop.run(tick, stop), platform::LoopExit::kTickLimit);
    allocations = scope.allocations();
  }
  EXPECT_EQ(allocations, 0U);
  EXPECT_EQ(tick.degraded, 0U);
  EXPECT_EQ(rig->tick->counters().frames_received, 3U * 100'000U);
  EXPECT_EQ(rig->tick->counters().send_errors, 0U);
  // 100 Hz wrench and 10 Hz heartbeat over 100 s (the first of each on tick 0); the
  // heartbeat and status also go out on each change of state (INIT on the first
  // tick, then RUN): two more.
  EXPECT_NEAR(static_cast<double>(tick.wrenches), 10'000.0, 1.0);
  EXPECT_NEAR(static_cast<double>(tick.heartbeats), 1'002.0, 1.0);
  // Statics: at rest the boom presses its whole weight down on the truck, and with
  // gravity along -z nothing sideways. 2 N per bit on the wire.
  const auto& w = rig->monitor_rx.cg_wrench().value();
  EXPECT_NEAR(w.force_N[2], -rig->total_mass_kg * rig->gravity, 1.0 + 1e-9);
  EXPECT_NEAR(w.force_N[0], 0.0, 1.0);
  EXPECT_NEAR(w.force_N[1], 0.0, 1.0);
  // Valid input from the first tick: RUN after the estimator's settling ticks, holding
  // the boom where it is with efforts on every tick.
  EXPECT_EQ(rig->monitor_rx.ecu_heartbeat().value().state, can::NodeState::kOperational);
  EXPECT_EQ(rig->monitor_rx.controller_status().value().mode, can::ControllerMode::kActive);
  EXPECT_EQ(rig->monitor_rx.controller_status().value().fault_code, 0U);
  EXPECT_NEAR(static_cast<double>(tick.statuses), 1'002.0, 1.0);
  EXPECT_EQ(tick.commands, 100'000U);
  EXPECT_EQ(rig->monitor_rx.joint_commands().value().mode, can::CommandMode::kEffort);
  // Holding still under gravity compensation: the lower boom carries the boom's moment.
  EXPECT_GT(std::fabs(rig->monitor_rx.joint_commands().value().effort_Nm_or_N[1]), 1000.0);
  EXPECT_EQ(rig->monitor_rx.controller_status().value().overrun_count, 0U);
}

TEST(EcuTick, OverrunsReachTheControllerStatusOnTheBus) {
  auto rig = std::make_unique<Rig>();
  std::string error;
  ASSERT_TRUE(rig->init(error)) << error;
  SensorThenEcu tick(*rig);
  rig->tick->on_overrun(2, 0);  // as the loop reports them
  rig->tick->on_overrun(3, 0);
  test::FakeTimeSource time;
  platform::LoopConfig c;
  c.max_ticks = 300;
  platform::PeriodicLoop loop(time, c);
  std::atomic<bool> stop{false};
  ASSERT_EQ(loop.run(tick, stop), platform::LoopExit::kTickLimit);
  ASSERT_GE(tick.statuses, 2U);
  EXPECT_EQ(rig->monitor_rx.controller_status().value().overrun_count, 5U);
  // Reported to the fault machine as one overrun tick: below its burst limit.
  EXPECT_EQ(rig->monitor_rx.controller_status().value().mode, can::ControllerMode::kActive);
}

TEST(EcuTick, StaleInputIsReportedAsDegraded) {
  auto rig = std::make_unique<Rig>();
  std::string error;
  ASSERT_TRUE(rig->init(error)) << error;
  SensorThenEcu tick(*rig);
  test::FakeTimeSource time;
  platform::LoopConfig c;
  c.max_ticks = 100;
  platform::PeriodicLoop loop(time, c);
  std::atomic<bool> stop{false};
  ASSERT_EQ(loop.run(tick, stop), platform::LoopExit::kTickLimit);
  EXPECT_EQ(tick.degraded, 0U);
  tick.sending = false;  // the sensor goes quiet
  ASSERT_EQ(loop.run(tick, stop), platform::LoopExit::kTickLimit);
  // The control receiver's timeout is 10 ms (RxConfig): from then on every period is stale.
  EXPECT_GE(tick.degraded, 85U);
  EXPECT_LE(tick.degraded, 92U);
  EXPECT_EQ(rig->tick->counters().stale_periods, tick.degraded);
  // Stale for 100 ticks: HOLD (after 10 ticks), not yet FAULT (after 500 more).
  EXPECT_EQ(rig->node.output().fault.state, control::SystemState::kHold);
}

bool same_filters(const hal::CanFilterList& a, const hal::CanFilterList& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].id != b[i].id || a[i].mask != b[i].mask || a[i].extended != b[i].extended ||
        a[i].expected_dlc != b[i].expected_dlc) {
      return false;
    }
  }
  return true;
}

// boomrt-ecu's socket and loopbench's ECU node install the one ECU receive filter
// (the simulator's ECU and the tests above call the same function).
TEST(EcuReceiveFilter, BoomrtEcuAndLoopbenchInstallTheSameList) {
  const config::MachineConfig<kJoints> machine = test::default_machine();
  const ecu::TiltSensorSetup tilt = config::tilt_sensor_setup_from(machine.tilt);
  ASSERT_TRUE(tilt.present) << "the shipped machine has a tilt sensor";
  const can::CanAddressing addressing{};
  hal::EcuReceiveConfig rx;
  rx.addressing = addressing;
  rx.tilt_sensor = true;
  rx.tilt_source_address = tilt.receiver.source_address;
  hal::CanFilterList expected;
  ASSERT_TRUE((hal::ecu_receive_filters<double, kJoints>(rx, expected)));

  hal::SocketCanConfig ecu_cfg;
  ASSERT_TRUE(ecu_socket_config(addressing, tilt, ecu_cfg));
  EXPECT_TRUE(same_filters(ecu_cfg.filters, expected)) << "boomrt-ecu";

  auto bench = std::make_unique<loopbench::SyntheticTick>();
  std::string error;
  ASSERT_TRUE(bench->init(machine, 1e-3, error)) << error;
  EXPECT_TRUE(same_filters(bench->ecu_port().filters(), expected)) << "boomrt-loopbench";
}

}  // namespace
}  // namespace boomrt::ecu
