// The boom's CAN node against core's whole ECU node (dispatcher, executive, fault
// state machine, transmit side) on a simulated wire, the boom held still at a pose:
// every frame between them is a real boomrt frame. Each fault the node injects (and
// the two the runner applies: bus down, ECU stall) gets the ECU reaction the fault
// state machine documents, at its exact tick, and the boom is never driven by a
// stale command. The chassis tilt sensor (sim::TiltSensorNode) is on the same wire,
// with the tilt faults the runner applies to it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "boomrt/ecu/ecu_node.hpp"
#include "boomrt/machine_file/machine_config.hpp"
#include "boomrt/sim/boom_can_node.hpp"
#include "boomrt/sim/tilt_faults.hpp"
#include "boomrt/sim/tilt_sensor_node.hpp"
#include "shipped_machines.hpp"

namespace {

using namespace boomrt;
using sim::ActuatorMode;
using control::SystemState;
using sim::FaultKind;
using Vec5 = VecN<double, 5>;

constexpr std::uint64_t kPeriod_us = 1000;
constexpr std::uint64_t kCommandTimeout_us = 20000;

struct Wire {
  config::MachineConfig<5> cfg;
  Model<double, 5> boom;
  truck::TruckModel<double> truck;
  ecu::ExecutiveConfig<double, 5> ecfg;
  ecu::EcuNode<double, 5> ecu;
  sim::BoomCanNode<5> node;
  sim::TiltSensorNode tilt;                // core's receiver defaults: 0xE2, 30 ms timeout
  sim::ChassisAttitude attitude{};         // the truth it measures
  can::CanAddressing addr;
  Vec5 q = Vec5::Zero();
  std::uint64_t now_us = 0;
  // What the boom's actuators got at the last period, and the ECU's state then.
  sim::ActuatorCommand<5> applied;
  SystemState state = SystemState::kInit;

  Wire() {
    cfg = test::default_machine();
    EXPECT_TRUE(build_model(cfg.boom, boom).ok());
    truck::TruckField f;
    EXPECT_EQ(truck::build_truck(cfg.truck, truck, &f), truck::BuildStatus::kOk);
    ecfg = ecu::executive_config_for(boom, cfg.control.kp, cfg.control.kd);
    ecfg.stability = cfg.stability;
    EXPECT_EQ(ecu.configure(boom, truck, ecfg, addr, 0), ecu::ExecutiveConfigError::kOk);
    node.configure(addr, kCommandTimeout_us, 0);
    EXPECT_TRUE(tilt.configure(sim::TiltSensorConfig{}, 0));
    q << 0.5, 0.261799, 0.1, 0.2, -0.3;
  }

  // One period as the scenario runner does it: boom frames -> ECU, ECU tick,
  // ECU frames -> boom, flood frames -> both. Bus down: nothing crosses the wire;
  // ECU stall: the ECU neither reads nor ticks.
  void period() {
    const bool bus_down = node.fault_active(FaultKind::kBusDown, now_us);
    const bool stall = node.fault_active(FaultKind::kEcuStall, now_us);
    sim::BoomCanNode<5>::TxFrames boom_tx, flood;
    node.publish(now_us, q, boom_tx);
    node.flood_frames(now_us, flood);
    can::Frame tilt_frame;
    const bool tilt_sent = tilt.publish(now_us, attitude, sim::tilt_fault_at(node.faults(), now_us), tilt_frame);
    if (!bus_down && !stall) {
      for (std::size_t i = 0; i < boom_tx.count; ++i) ecu.receive(boom_tx.frames[i], now_us);
      for (std::size_t i = 0; i < flood.count; ++i) ecu.receive(flood.frames[i], now_us);
      if (tilt_sent) ecu.receive(tilt_frame, now_us);
    }
    if (!stall) {
      ecu::EcuNode<double, 5>::TxFrames ecu_tx;
      ecu.step(now_us, 0, ecu_tx);
      if (!bus_down) {
        for (std::size_t i = 0; i < ecu_tx.count; ++i) node.receive(ecu_tx.frames[i], now_us);
      }
    }
    if (!bus_down) {
      for (std::size_t i = 0; i < flood.count; ++i) node.receive(flood.frames[i], now_us);
    }
    applied = node.command(now_us);
    state = ecu.output().fault.state;
    now_us += kPeriod_us;
  }

  // Runs until now_us reaches t_us; returns the first time the ECU was in `s`
  // (or ~0 when never).
  std::uint64_t run_until(std::uint64_t t_us, SystemState s) {
    std::uint64_t first = ~std::uint64_t{0};
    while (now_us < t_us) {
      const std::uint64_t t = now_us;
      period();
      if (state == s && first == ~std::uint64_t{0}) first = t;
    }
    return first;
  }
};

TEST(BoomNodeWithEcu, ChainCarriesPositionsCommandsAndTelemetry) {
  Wire w;
  const std::uint32_t init_ticks = w.ecfg.fault.init_valid_ticks;
  // Tick 1 is at 0 ms: RUN on the tick that completes init_valid_ticks valid inputs.
  EXPECT_EQ(w.run_until(300000, SystemState::kRun), (init_ticks - 1) * kPeriod_us);
  ASSERT_EQ(w.state, SystemState::kRun);
  // The boom applies exactly what the ECU commanded this tick (to the wire's 0.1 N m).
  ASSERT_EQ(w.applied.mode, ActuatorMode::kEffort);
  double max_effort = 0;
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(w.applied.effort_Nm_or_N[static_cast<std::size_t>(i)], w.ecu.output().command.effort[i], 0.05 + 1e-9);
    max_effort = std::fmax(max_effort, std::fabs(w.ecu.output().command.effort[i]));
  }
  EXPECT_GT(max_effort, 1000.0) << "gravity compensation of a 1 t boom: commands are not trivially zero";
  // Telemetry decoded by the boom node equals the ECU's output to the wire's resolution.
  const sim::EcuTelemetry& t = w.node.telemetry();
  ASSERT_TRUE(t.cg_wrench.has && t.wheel_loads.has && t.stability.has && t.envelope_status.has);
  ASSERT_TRUE(t.controller_status.has && t.ecu_heartbeat.has);
  EXPECT_EQ(t.wheel_loads.time_us, 290000U) << "100 Hz on absolute time";
  EXPECT_EQ(t.controller_status.time_us, 200000U) << "10 Hz on absolute time";
  EXPECT_EQ(t.controller_status.value.mode, can::ControllerMode::kActive);
  EXPECT_EQ(t.ecu_heartbeat.value.state, can::NodeState::kOperational);
  // The last telemetry went out at 290 ms; the wrench is steady (the boom is still).
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(t.cg_wrench.value.force_N[static_cast<std::size_t>(i)], w.ecu.output().cg_wrench.force_N[i], 1.0 + 1e-6);
    EXPECT_NEAR(t.cg_wrench.value.moment_Nm[static_cast<std::size_t>(i)], w.ecu.output().cg_wrench.moment_Nm[i], 5.0 + 1e-6);
  }
  for (std::size_t c = 0; c < 4; ++c) {
    EXPECT_NEAR(t.wheel_loads.value.load_N[c], w.ecu.output().wheel_loads.load_N[c], 25.0 + 1e-6);
  }
  EXPECT_LT(t.cg_wrench.value.force_N[2], -9000.0) << "the boom's weight";
  // Nothing on either side was refused; the ECU saw the boom's heartbeat.
  EXPECT_EQ(w.ecu.counters().frames_rejected, 0U);
  EXPECT_EQ(w.ecu.counters().frames_ignored, 0U);
  EXPECT_TRUE(w.ecu.dispatcher().boom_heartbeat().has_value());
  EXPECT_EQ(w.node.counters().telemetry_rejected, 0U);
  EXPECT_EQ(w.node.counters().command_samples, 300U);
  EXPECT_EQ(w.node.counters().command_timeouts, 0U);
}

// Sensor-side faults that leave the ECU without valid input: RUN -> HOLD exactly
// stale_after_ticks after the last valid sample, HOLD -> RUN after
// recover_valid_ticks valid samples once it ends. The ECU keeps commanding (hold
// position), so the boom's commands are always fresh.
struct InputFaultCase {
  FaultKind kind;
  std::uint64_t first_valid_after_us;  // after the window's end: the first sample the ECU takes
};

class InputFault : public ::testing::TestWithParam<InputFaultCase> {};

TEST_P(InputFault, HoldsAtItsTickAndRecovers) {
  Wire w;
  const InputFaultCase c = GetParam();
  // 63 periods: not a multiple of the counter's 15 values. After 60 unseen samples the
  // counter would be back at delta 1 (E2E's blind spot for long gaps), and a CRC
  // fault would end with the first good sample taken.
  constexpr std::uint64_t kStart = 100000, kEnd = 163000;
  ASSERT_TRUE(w.node.add_fault({c.kind, kStart, kEnd, 0, 0}));
  ASSERT_EQ(w.run_until(kStart, SystemState::kHold), ~std::uint64_t{0});
  ASSERT_EQ(w.state, SystemState::kRun);
  const std::uint64_t stale = w.ecfg.fault.stale_after_ticks;
  const std::uint64_t held_at = w.run_until(kEnd, SystemState::kHold);
  // The last valid sample was the one at kStart - 1 ms.
  EXPECT_EQ(held_at, kStart - kPeriod_us + stale * kPeriod_us) << sim::to_string(c.kind);
  EXPECT_EQ(w.node.counters().command_timeouts, 0U) << "the ECU kept commanding";
  const std::uint64_t recovered = w.run_until(kEnd + 50000, SystemState::kRun);
  const std::uint64_t recover = w.ecfg.fault.recover_valid_ticks;
  EXPECT_EQ(recovered, kEnd + c.first_valid_after_us + (recover - 1) * kPeriod_us) << sim::to_string(c.kind);
  std::printf("[ fault    ] %-15s hold after %llu ms, run again %llu ms after the window\n",
              sim::to_string(c.kind), static_cast<unsigned long long>((held_at - kStart) / 1000 + 1),
              static_cast<unsigned long long>((recovered - kEnd) / 1000));
}

INSTANTIATE_TEST_SUITE_P(
    BoomNodeWithEcu, InputFault,
    ::testing::Values(
        // Silence: the sequence resumes where it stopped, so the first sample is valid.
        InputFaultCase{FaultKind::kSensorSilence, 0},
        // Frozen: the next counter after the window is +1 from the frozen one.
        InputFaultCase{FaultKind::kFrozenCounter, 0},
        // CRC: the counter ran on 63 samples, delta 64 mod 15 = 4: the first good sample
        // is a wrong sequence, the next is ok.
        InputFaultCase{FaultKind::kCrcCorruption, kPeriod_us}),
    [](const ::testing::TestParamInfo<InputFaultCase>& i) {
      std::string n = sim::to_string(i.param.kind);
      for (char& ch : n) {
        if (ch == '-') ch = '_';
      }
      return n;
    });

TEST(BoomNodeWithEcu, SmallCounterJumpsAreToleratedLargeOnesCostOneSample) {
  Wire w;
  ASSERT_TRUE(w.node.add_fault({FaultKind::kCounterJump, 50000, 80000, 0, 1}));   // delta 2 every sample
  ASSERT_TRUE(w.node.add_fault({FaultKind::kCounterJump, 100000, 101000, 0, 6})); // one wrong sequence
  EXPECT_EQ(w.run_until(200000, SystemState::kHold), ~std::uint64_t{0}) << "never left RUN";
  EXPECT_EQ(w.state, SystemState::kRun);
  EXPECT_EQ(w.ecu.dispatcher().joint_positions().receiver(0).counters().lost_frames, 30U);
  EXPECT_EQ(w.ecu.dispatcher().joint_positions().receiver(0).counters().wrong_sequence, 1U);
}

TEST(BoomNodeWithEcu, AngleJumpPassesE2EAndTheEstimatorRejectsIt) {
  Wire w;
  ASSERT_TRUE(w.node.add_fault({FaultKind::kAngleJump, 100000, 300000, 1, 0.35}));
  w.run_until(100000, SystemState::kHold);
  ASSERT_EQ(w.state, SystemState::kRun);
  const std::uint64_t held_at = w.run_until(300000, SystemState::kHold);
  EXPECT_EQ(w.ecu.counters().frames_rejected, 0U) << "E2E accepts every jumped frame";
  EXPECT_EQ(held_at, 100000 - kPeriod_us + w.ecfg.fault.stale_after_ticks * kPeriod_us);
  // Rejected max_consecutive_rejects times in a row: joint lost -> FAULT, latched.
  EXPECT_EQ(w.state, SystemState::kFault);
  EXPECT_EQ(w.ecu.output().fault.cause, control::FaultCause::kEstimatorLost);
  EXPECT_EQ(w.applied.mode, ActuatorMode::kHold) << "FAULT: load-holding valves";
  w.run_until(400000, SystemState::kRun);
  EXPECT_EQ(w.state, SystemState::kFault) << "latched until a reset";
}

TEST(BoomNodeWithEcu, EcuStallAndBusDownTimeTheBoomOutToHold) {
  for (FaultKind kind : {FaultKind::kEcuStall, FaultKind::kBusDown}) {
    Wire w;
    constexpr std::uint64_t kStart = 100000, kEnd = 150000;
    ASSERT_TRUE(w.node.add_fault({kind, kStart, kEnd, 0, 0}));
    w.run_until(kStart, SystemState::kRun);
    ASSERT_EQ(w.state, SystemState::kRun);
    std::uint64_t hold_at = ~std::uint64_t{0};
    while (w.now_us < kEnd) {
      const std::uint64_t t = w.now_us;
      w.period();
      if (t < kStart + kCommandTimeout_us - kPeriod_us) {
        ASSERT_EQ(w.applied.mode, ActuatorMode::kEffort) << sim::to_string(kind) << " at " << t;
      } else if (hold_at == ~std::uint64_t{0} && w.applied.mode == ActuatorMode::kHold) {
        hold_at = t;
      }
      if (t >= kStart + kCommandTimeout_us - kPeriod_us) {
        ASSERT_EQ(w.applied.mode, ActuatorMode::kHold) << "never a stale command, at " << t;
      }
    }
    // Last command at kStart - 1 ms; held command_timeout_us later.
    EXPECT_EQ(hold_at, kStart - kPeriod_us + kCommandTimeout_us) << sim::to_string(kind);
    EXPECT_EQ(w.node.counters().command_timeouts, 1U);
    w.period();
    if (kind == FaultKind::kBusDown) {
      // The ECU kept ticking behind the dead bus: its counter ran on 50 samples,
      // delta 51 mod 15 = 6 is a wrong sequence, and the boom holds one more period.
      EXPECT_EQ(w.applied.mode, ActuatorMode::kHold);
      EXPECT_EQ(w.node.counters().command_wrong_sequence, 3U);
      w.period();
      // The ECU went to HOLD behind the dead bus (valves: kHold) and needs
      // recover_valid_ticks fresh samples back in RUN before it drives again.
      for (std::uint32_t k = 0; k < w.ecfg.fault.recover_valid_ticks && w.applied.mode != ActuatorMode::kEffort; ++k) {
        EXPECT_EQ(w.applied.mode, ActuatorMode::kHold) << "HOLD holds on the valves";
        w.period();
      }
    }
    // A stalled ECU resumes its sequence where it stopped: taken at once.
    EXPECT_EQ(w.applied.mode, ActuatorMode::kEffort) << sim::to_string(kind);
  }
}

TEST(BoomNodeWithEcu, StartupWithoutSensorsFaultsAtTheStartupTimeout) {
  Wire w;
  ASSERT_TRUE(w.node.add_fault({FaultKind::kSensorSilence, 0, 5000000, 0, 0}));
  const std::uint64_t timeout = w.ecfg.fault.startup_timeout_ticks;
  std::uint64_t fault_at = ~std::uint64_t{0};
  while (w.now_us < (timeout + 100) * kPeriod_us) {
    const std::uint64_t t = w.now_us;
    w.period();
    ASSERT_NE(w.applied.mode, ActuatorMode::kEffort) << "never driven without sensors, at " << t;
    if (w.state == SystemState::kFault && fault_at == ~std::uint64_t{0}) fault_at = t;
  }
  // Tick 1 at 0 ms: INIT faults on tick startup_timeout_ticks.
  EXPECT_EQ(fault_at, (timeout - 1) * kPeriod_us);
  EXPECT_EQ(w.ecu.output().fault.cause, control::FaultCause::kStartupTimeout);
  EXPECT_EQ(w.applied.mode, ActuatorMode::kHold);
  EXPECT_EQ(w.node.telemetry().controller_status.value.mode, can::ControllerMode::kFault);
  EXPECT_EQ(w.node.counters().position_samples_sent, 0U);
}

TEST(BoomNodeWithEcu, CommandFloodIsIgnoredByBothNodes) {
  Wire w;
  ASSERT_TRUE(w.node.add_fault({FaultKind::kCommandFlood, 50000, 150000, 0, 12}));
  EXPECT_EQ(w.run_until(200000, SystemState::kHold), ~std::uint64_t{0});
  EXPECT_EQ(w.state, SystemState::kRun);
  EXPECT_EQ(w.node.counters().command_foreign_source, 1200U);
  EXPECT_EQ(w.ecu.dispatcher().counters().foreign_source, 1200U);
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(w.applied.effort_Nm_or_N[static_cast<std::size_t>(i)], w.ecu.output().command.effort[i], 0.05 + 1e-9);
  }
}

// The tilt sensor's truth reaches the ECU as its chassis attitude, ISO 8855 both ends
// (J1939's z-down pitch on the wire between), to the sensor's noise.
TEST(BoomNodeWithEcu, TheTiltSensorsTruthIsTheEcusAttitudeWithItsSigns) {
  Wire w;
  w.attitude = sim::ChassisAttitude{0.03, -0.02};  // left side up, nose up
  ASSERT_TRUE(w.tilt.configure(sim::TiltSensorConfig{}, 0, w.attitude));  // standing there from the start
  w.run_until(200000, SystemState::kHold);
  ASSERT_EQ(w.state, SystemState::kRun);
  const double noise = w.tilt.config().noise_std_rad;
  EXPECT_NEAR(w.ecu.input().chassis_roll_rad, 0.03, 5 * noise);
  EXPECT_NEAR(w.ecu.input().chassis_pitch_rad, -0.02, 5 * noise);
  EXPECT_EQ(w.ecu.counters().tilt_frames_accepted, 20U);
}

struct TiltFaultCase {
  FaultKind kind;
  std::uint64_t first_invalid_us;  // the first tick the attitude is not usable
};

class TiltInputFault : public ::testing::TestWithParam<TiltFaultCase> {};

// From 100 to 163 ms: HOLD on the attitude_stale_after_ticks-th invalid tick, RUN
// again recover_valid_ticks after the first good frame (170 ms).
TEST_P(TiltInputFault, HoldsAtItsTickWithTheAttitudeCauseAndRecovers) {
  Wire w;
  const TiltFaultCase c = GetParam();
  ASSERT_TRUE(w.node.add_fault({c.kind, 100000, 163000, 0, 0.2}));
  ASSERT_EQ(w.run_until(100000, SystemState::kHold), ~std::uint64_t{0});
  const std::uint64_t held_at = w.run_until(163000, SystemState::kHold);
  EXPECT_EQ(held_at, c.first_invalid_us + (w.ecfg.fault.attitude_stale_after_ticks - 1) * kPeriod_us);
  EXPECT_EQ(w.ecu.output().fault.cause, control::FaultCause::kAttitudeInvalid);
  const std::uint64_t recovered = w.run_until(300000, SystemState::kRun);
  EXPECT_EQ(recovered, 170000 + (w.ecfg.fault.recover_valid_ticks - 1) * kPeriod_us);
  EXPECT_EQ(w.tilt.counters().silenced_slots + w.tilt.counters().faulted_frames, 7U);
}

INSTANTIATE_TEST_SUITE_P(
    BoomNodeWithEcu, TiltInputFault,
    ::testing::Values(
        // Silent: the last frame at 90 ms, the 30 ms timeout passes at 120 ms.
        TiltFaultCase{FaultKind::kTiltSilence, 120000},
        // Not functional, or 0.2 rad off (20 deg/s x 10 ms allows 3.5 mrad): from the
        // first such frame, at 100 ms.
        TiltFaultCase{FaultKind::kTiltNotFunctional, 100000}, TiltFaultCase{FaultKind::kTiltJump, 100000}),
    [](const ::testing::TestParamInfo<TiltFaultCase>& i) {
      std::string n = sim::to_string(i.param.kind);
      for (char& ch : n) {
        if (ch == '-') ch = '_';
      }
      return n;
    });

}  // namespace
