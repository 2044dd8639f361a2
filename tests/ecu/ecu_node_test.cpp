// The ECU node closed around the RK4 boom plant with nothing but CAN frames between
// them: the boom's sensor node encodes JointPositions, the operator console SetPoint,
// the ECU node answers with JointCommands (decoded by the boom's actuator side) and
// telemetry; the chassis tilt sensor sends SSI2 every 10 ms. The machine file's
// defaults configure it (executive_config_from, tilt_sensor_setup_from), so these
// tests also check that the shipped gains close a well-damped loop.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "boomrt/ecu/ecu_node.hpp"
#include "boomrt/machine_file/executive_config.hpp"
#include "boomrt/machine_file/machine_config.hpp"
#include "boomrt/machine_file/tilt_sensor_config.hpp"
#include "boomrt/truck/build_truck.hpp"
#include "boom_plant.hpp"
#include "shipped_machines.hpp"

namespace boomrt::test {
namespace {

constexpr double kDt = 0.001;

VecN<double, 5> pose(double a, double b, double c, double d, double e) {
  VecN<double, 5> q;
  q << a, b, c, d, e;
  return q;
}

template <int N>
struct RigN {
  using Node = ecu::EcuNode<double, N>;
  using Set = can::MessageSet<double, N>;
  config::MachineConfig<N> cfg;
  Model<double, N> boom;
  truck::TruckModel<double> truck;
  ecu::ExecutiveConfig<double, N> ecfg;
  can::CanAddressing addr{};
  Node node;
  typename Node::TxFrames tx;
  can::RxDispatcher<double, N> boom_side;  // the actuators and a telemetry listener
  BoomPlant<N> plant;
  std::uint64_t now_us = 1'000'000;
  std::uint64_t ticks = 0;
  bool sensors = true;
  bool bus_up = true;  // false: no frame reaches the ECU or leaves it (link down)
  bool resyncing = false;  // after a link-down: a receiver may see its counter jump once
  std::uint8_t position_counter = 0;
  std::uint8_t set_point_counter = 0;
  std::uint8_t tip_set_point_counter = 0;
  can::CommandMode actuator_mode = can::CommandMode::kDisabled;
  VecN<double, N> actuator_effort = VecN<double, N>::Zero();
  std::uint64_t commands_received = 0;
  std::uint64_t kind_frames[16] = {};  // frames sent by the ECU, by MessageKind
  // The chassis tilt sensor: SSI2 on absolute 10 ms slots while `tilt` (and the bus).
  ecu::TiltSensorSetup tilt_setup{};
  bool tilt = true;
  double tilt_roll_rad = 0, tilt_pitch_rad = 0;  // what it reads, ISO 8855 (pitch nose down)
  can::FigureOfMerit tilt_fom = can::FigureOfMerit::kFullyFunctional;
  bool tilt_roll_not_available = false;  // roll bytes sent as J1939's "not available"
  std::uint64_t next_tilt_us = now_us;
  std::uint64_t tilt_frames_sent = 0;

  explicit RigN(const char* file = "config/f450_boom.toml") {
    cfg = shipped_machine<N>(file);
    config::ConfigError err;
    EXPECT_TRUE(config::build_model_from(cfg, boom, err)) << err.to_string();
    // The rig's boom side sends positions only, no JointEfforts: nothing to weigh the
    // payload with (the payload tests close that loop: tests/sim, executive_test).
    cfg.control.executive.payload.estimate = false;
    truck::TruckField f;
    EXPECT_EQ(truck::build_truck(cfg.truck, truck, &f), truck::BuildStatus::kOk);
    ecfg = config::executive_config_from(cfg, boom, kDt);
    ecfg.compensate_truck_lean = false;  // the rig's plant sits on a rigid base: no lean
    tilt_setup = config::tilt_sensor_setup_from(cfg.tilt);
    EXPECT_TRUE(node.set_tilt_sensor(tilt_setup));
    EXPECT_EQ(node.configure(boom, truck, ecfg, addr, now_us), ecu::ExecutiveConfigError::kOk);
    boom_side.configure(addr, can::RxConfig{}, now_us);
    plant.model = &boom;
  }

  std::array<can::Frame, Set::Positions::kSpec.frames> position_frames() {
    can::JointPositions<double, N> p;
    const VecN<double, N> m = plant.measured();
    for (int i = 0; i < N; ++i) p.position_rad_or_m[static_cast<std::size_t>(i)] = m[i];
    std::array<can::Frame, Set::Positions::kSpec.frames> f{};
    EXPECT_EQ(can::encode_all<typename Set::Positions>(p, position_counter, addr, f), can::EncodeStatus::kOk);
    position_counter = can::next_alive_counter(position_counter);
    return f;
  }

  void send_set_point(const VecN<double, N>& target, double move_time_s, std::uint8_t sequence, bool reset = false) {
    can::SetPoint<double, N> sp;
    for (int i = 0; i < N; ++i) sp.position_rad_or_m[static_cast<std::size_t>(i)] = target[i];
    sp.move_time_s = move_time_s;
    sp.sequence = sequence;
    sp.reset_request = reset;
    send_sample<typename Set::SetPoint>(sp, set_point_counter);
  }

  // One sample of M from an operator's node, every frame with one alive counter.
  template <class M>
  void send_sample(const typename M::Value& v, std::uint8_t& counter) {
    std::array<can::Frame, M::kSpec.frames> f{};
    ASSERT_EQ(can::encode_all<M>(v, counter, addr, f), can::EncodeStatus::kOk);
    counter = can::next_alive_counter(counter);
    for (const can::Frame& x : f) node.receive(x, now_us);
  }

  // The operator's tip set point (truck axes), as its three frames.
  void send_tip_set_point(const Vec3<double>& tip_truck_m, double move_time_s, std::uint8_t sequence,
                          can::TipMode mode = can::TipMode::kStable) {
    can::TipSetPoint<double> tsp;
    tsp.tip_truck_m = {tip_truck_m.x(), tip_truck_m.y(), tip_truck_m.z()};
    tsp.move_time_s = move_time_s;
    tsp.sequence = sequence;
    tsp.mode = mode;
    send_sample<typename Set::TipSetPoint>(tsp, tip_set_point_counter);
  }

  // The tilt sensor's frame for this slot (SAE J670 on the wire: pitch nose up).
  can::Frame tilt_frame() const {
    can::SlopeSensor2 v;
    v.roll_rad = tilt_roll_rad;
    v.pitch_rad = -tilt_pitch_rad;
    v.roll_figure_of_merit = tilt_fom;
    v.pitch_figure_of_merit = can::FigureOfMerit::kFullyFunctional;
    can::Frame f;
    EXPECT_EQ(can::encode_ssi2(v, tilt_setup.receiver.source_address, can::kSsi2DefaultPriority, f),
              can::EncodeStatus::kOk);
    if (tilt_roll_not_available) {
      for (std::size_t i = 3; i < 6; ++i) f.data[i] = 0xFF;  // bits 24-47
    }
    return f;
  }

  // One tick: sensor frames -> ECU node -> frames -> actuators -> plant.
  void tick() {
    if (sensors && bus_up) {
      for (const can::Frame& f : position_frames()) node.receive(f, now_us);
    }
    if (now_us >= next_tilt_us) {
      if (tilt && bus_up) {
        node.receive(tilt_frame(), now_us);
        ++tilt_frames_sent;
      }
      while (next_tilt_us <= now_us) next_tilt_us += can::kSsi2Period_us;
    }
    node.step(now_us, 0, tx);
    for (std::size_t i = 0; i < (bus_up ? tx.count : 0U); ++i) {
      const can::DispatchResult r = boom_side.dispatch(tx.frames[i], now_us);
      ++kind_frames[static_cast<int>(r.kind)];
      if (!resyncing) {
        EXPECT_EQ(r.e2e, can::E2EStatus::kOk) << can::to_string(r.kind);
      }
    }
    if (boom_side.joint_commands().poll(now_us) == can::E2EStatus::kOk) {
      ++commands_received;
      const auto& c = boom_side.joint_commands().value();
      actuator_mode = c.mode;
      for (int i = 0; i < N; ++i) actuator_effort[i] = c.effort_Nm_or_N[static_cast<std::size_t>(i)];
    }
    plant.step(actuator_effort, actuator_mode, kDt);
    now_us += 1000;
    ++ticks;
  }

  control::SystemState state() const { return node.output().fault.state; }

  // Ticks until the state changes from `s` (at most `limit`); the count.
  std::uint64_t ticks_while(control::SystemState s, std::uint64_t limit) {
    std::uint64_t k = 0;
    while (state() == s && k < limit) {
      tick();
      ++k;
    }
    return k;
  }

  void run_until_running() {
    ticks_while(control::SystemState::kInit, 1000);
    ASSERT_EQ(state(), control::SystemState::kRun);
  }
};

using Rig = RigN<5>;

TEST(EcuNode, AStepBeforeAnAcceptedConfigurationSendsNothingAndCountsIt) {
  ecu::EcuNode<double, 5> node;
  ecu::EcuNode<double, 5>::TxFrames tx;
  tx.count = 3;
  node.step(1000, 0, tx);
  node.step(2000, 0, tx);
  EXPECT_EQ(tx.count, 0U);
  EXPECT_EQ(node.counters().unconfigured_ticks, 2U);
  EXPECT_EQ(node.counters().frames_sent, 0U);
}

TEST(EcuNode, ReachesASetPointSentAsAFrameWithTheShippedGains) {
  Rig rig;
  rig.plant.q = pose(0, 0.261799, 0, 0, 0);  // the paper's Simulation 1
  rig.run_until_running();
  const VecN<double, 5> target = pose(1.0472, 0.261799, 0.3, 0.5, -0.4);
  double worst_overshoot_m = 0;
  VecN<double, 5> lo = VecN<double, 5>::Constant(1e9), hi = VecN<double, 5>::Constant(-1e9);
  for (int k = 0; k < 10000; ++k) {
    if (k % 100 == 0) rig.send_set_point(target, 3.0, 7);  // repeated at 10 Hz, one sequence
    rig.tick();
    worst_overshoot_m = std::max(worst_overshoot_m, rig.plant.q[3] - target[3]);
    if (k >= 9000) {  // the last second
      lo = lo.cwiseMin(rig.plant.q);
      hi = hi.cwiseMax(rig.plant.q);
    }
  }
  EXPECT_EQ(rig.state(), control::SystemState::kRun);
  EXPECT_EQ(rig.node.counters().set_points, 1U) << "repeats of one sequence are one set point";
  EXPECT_EQ(rig.node.output().counters.set_points_accepted, 1U);
  EXPECT_LT((rig.plant.q - target).cwiseAbs().maxCoeff(), 0.002) << rig.plant.q.transpose();
  // Well damped: the light extension does not ring past its target (5 mm).
  EXPECT_LT(worst_overshoot_m, 0.005);
  // Settled, no limit cycle: over the last second every joint stays within 1e-4 rad
  // (or m), ten encoder steps, peak to peak.
  EXPECT_LT((hi - lo).maxCoeff(), 1e-4) << (hi - lo).transpose();
  EXPECT_EQ(rig.actuator_mode, can::CommandMode::kEffort);
  // The envelope's view of the operator's command reaches the bus.
  const std::uint64_t sent = rig.kind_frames[static_cast<int>(can::MessageKind::kEnvelopeStatus)];
  for (int k = 0; k < 10 && rig.kind_frames[static_cast<int>(can::MessageKind::kEnvelopeStatus)] == sent; ++k) rig.tick();
  const can::EnvelopeStatus<double>& es = rig.boom_side.envelope_status().value();
  EXPECT_EQ(es.set_point_sequence, 7);
  EXPECT_FALSE(es.set_point_refused);
  EXPECT_NEAR(es.margin_m, rig.node.output().margin, 0.5e-4 + 1e-9);
  EXPECT_NEAR(es.velocity_scale, rig.node.output().envelope.velocity_scale, 0.0025 + 1e-9);
}

TEST(EcuNode, TelemetryRatesFollowAbsoluteTime) {
  Rig rig;
  for (int k = 0; k < 2000; ++k) rig.tick();  // 2 s
  EXPECT_EQ(rig.commands_received, 2000U);
  EXPECT_EQ(rig.kind_frames[static_cast<int>(can::MessageKind::kJointCommands)], 3U * 2000U);
  EXPECT_EQ(rig.kind_frames[static_cast<int>(can::MessageKind::kWheelLoads)], 200U);
  EXPECT_EQ(rig.kind_frames[static_cast<int>(can::MessageKind::kCgWrench)], 2U * 200U);
  EXPECT_EQ(rig.kind_frames[static_cast<int>(can::MessageKind::kStability)], 200U);
  EXPECT_EQ(rig.kind_frames[static_cast<int>(can::MessageKind::kEnvelopeStatus)], 200U);
  // 10 Hz, plus one at the change of state INIT -> RUN.
  EXPECT_EQ(rig.node.output().fault.state, control::SystemState::kRun);
  EXPECT_EQ(rig.kind_frames[static_cast<int>(can::MessageKind::kEcuHeartbeat)], 21U);
  EXPECT_EQ(rig.kind_frames[static_cast<int>(can::MessageKind::kControllerStatus)], 21U);
  // A 35 ms gap in the loop: the telemetry resumes on the next tick, no burst.
  rig.now_us += 35000;
  const std::uint64_t wheels = rig.kind_frames[static_cast<int>(can::MessageKind::kWheelLoads)];
  rig.tick();
  EXPECT_EQ(rig.kind_frames[static_cast<int>(can::MessageKind::kWheelLoads)], wheels + 1);
  for (int k = 0; k < 9; ++k) rig.tick();
  EXPECT_EQ(rig.kind_frames[static_cast<int>(can::MessageKind::kWheelLoads)], wheels + 1);
  rig.tick();
  EXPECT_EQ(rig.kind_frames[static_cast<int>(can::MessageKind::kWheelLoads)], wheels + 2);
}

TEST(EcuNode, StartUpWithoutSensorsNeverActuatesAndFaultsAfterTheConfiguredTimeout) {
  Rig rig;
  rig.sensors = false;
  const std::uint32_t timeout = rig.ecfg.fault.startup_timeout_ticks;
  ASSERT_EQ(timeout, control::ticks_covering(rig.cfg.control.reaction.startup_timeout_s, 0.001));
  for (std::uint32_t k = 1; k < timeout; ++k) {
    rig.tick();
    ASSERT_EQ(rig.state(), control::SystemState::kInit) << "tick " << k;
    ASSERT_EQ(rig.actuator_mode, can::CommandMode::kDisabled);
    ASSERT_EQ(rig.actuator_effort.cwiseAbs().maxCoeff(), 0.0);
  }
  rig.tick();  // tick `timeout`
  EXPECT_EQ(rig.state(), control::SystemState::kFault);
  EXPECT_EQ(rig.node.output().fault.cause, control::FaultCause::kStartupTimeout);
  EXPECT_EQ(rig.actuator_mode, can::CommandMode::kHold);  // the safe command
  for (int k = 0; k < 100; ++k) rig.tick();                // the next 10 Hz status
  EXPECT_EQ(rig.boom_side.controller_status().value().mode, can::ControllerMode::kFault);
  EXPECT_EQ(rig.boom_side.controller_status().value().fault_code & 0xFFU,
            static_cast<unsigned>(control::FaultCause::kStartupTimeout));
  EXPECT_EQ(rig.boom_side.ecu_heartbeat().value().state, can::NodeState::kFault);
}

TEST(EcuNode, SensorSilenceHoldsThenFaultsInTheConfiguredTicks) {
  Rig rig;
  rig.plant.q = pose(0.3, 0.4, 0.2, 0.1, -0.1);
  rig.run_until_running();
  for (int k = 0; k < 100; ++k) rig.tick();
  const control::FaultConfig& fc = rig.ecfg.fault;
  rig.sensors = false;  // the last sample arrived on the previous tick
  const std::uint64_t to_hold = rig.ticks_while(control::SystemState::kRun, 10000);
  EXPECT_EQ(rig.state(), control::SystemState::kHold);
  EXPECT_EQ(to_hold, fc.stale_after_ticks);
  // HOLD never servos on extrapolated state: the load-holding valves hold the boom.
  EXPECT_EQ(rig.actuator_mode, can::CommandMode::kHold);
  const VecN<double, 5> held = rig.plant.q;
  const std::uint64_t to_fault = rig.ticks_while(control::SystemState::kHold, 100000);
  EXPECT_EQ(rig.state(), control::SystemState::kFault);
  EXPECT_EQ(to_fault, fc.hold_max_ticks);
  EXPECT_EQ(rig.node.output().fault.cause, control::FaultCause::kInputStale);
  EXPECT_LT((rig.plant.q - held).cwiseAbs().maxCoeff(), 0.01) << "held, not driven, on estimated state";
  EXPECT_EQ(rig.actuator_mode, can::CommandMode::kHold);
  EXPECT_GT(rig.node.counters().position_timeouts, 0U);
}

TEST(EcuNode, AHoldThatTheBusNeverCarriedIsKeptInTheTransitionLog) {
  Rig rig;
  rig.plant.q = pose(0.3, 0.4, 0.2, 0.1, -0.1);
  rig.run_until_running();
  for (int k = 0; k < 100; ++k) rig.tick();
  const control::FaultConfig& fc = rig.ecfg.fault;
  // The link goes down for 300 ticks: the ECU holds, but every status frame saying
  // so is lost; when the link is back it recovers after recover_valid_ticks. Down and
  // up on a tilt sensor slot: its first frame back comes on the first tick back.
  while (rig.now_us != rig.next_tilt_us) rig.tick();
  const std::uint64_t down_us = rig.now_us;
  const std::uint64_t down_tick = rig.ticks;
  rig.bus_up = false;
  for (int k = 0; k < 300; ++k) rig.tick();
  EXPECT_EQ(rig.state(), control::SystemState::kHold);
  const std::uint64_t up_us = rig.now_us;
  rig.bus_up = true;
  rig.resyncing = true;
  const std::uint64_t to_run = rig.ticks_while(control::SystemState::kHold, 1000);
  EXPECT_EQ(rig.state(), control::SystemState::kRun);
  EXPECT_EQ(to_run, fc.recover_valid_ticks) << "valid from the first tick back";
  for (int k = 0; k < 200; ++k) rig.tick();
  EXPECT_EQ(rig.boom_side.controller_status().value().mode, can::ControllerMode::kActive)
      << "the bus only ever shows RUN";

  const auto& log = rig.node.transitions();
  ASSERT_EQ(log.size(), 3U);
  EXPECT_EQ(log.recorded(), 3U);
  EXPECT_EQ(log.overwritten(), 0U);
  EXPECT_EQ(log.at(0).from, control::SystemState::kInit);
  EXPECT_EQ(log.at(0).to, control::SystemState::kRun);
  EXPECT_EQ(log.at(0).tick, fc.init_valid_ticks);
  const ecu::StateTransition& hold = log.at(1);
  EXPECT_EQ(hold.from, control::SystemState::kRun);
  EXPECT_EQ(hold.to, control::SystemState::kHold);
  // The last sample arrived on tick down_tick; the stale_after_ticks-th tick without
  // one holds, at 1 ms a tick.
  EXPECT_EQ(hold.tick, down_tick + fc.stale_after_ticks);
  EXPECT_EQ(hold.time_us, down_us + 1000U * (fc.stale_after_ticks - 1U));
  const ecu::StateTransition& run = log.at(2);
  EXPECT_EQ(run.from, control::SystemState::kHold);
  EXPECT_EQ(run.to, control::SystemState::kRun);
  EXPECT_EQ(run.time_us, up_us + 1000U * (fc.recover_valid_ticks - 1U));
  EXPECT_EQ(run.cause, control::FaultCause::kNone);
}

TEST(EcuNode, TransitionLogKeepsTheNewestEntriesAndCountsTheOverwritten) {
  ecu::TransitionLog<3> log;
  for (std::uint32_t k = 1; k <= 5; ++k) {
    log.record({1000U * k, k, control::SystemState::kRun, control::SystemState::kHold, control::FaultCause::kNone});
  }
  ASSERT_EQ(log.size(), 3U);
  EXPECT_EQ(log.recorded(), 5U);
  EXPECT_EQ(log.overwritten(), 2U);
  EXPECT_EQ(log.at(0).tick, 3U);  // oldest kept
  EXPECT_EQ(log.at(1).tick, 4U);
  EXPECT_EQ(log.at(2).tick, 5U);
  EXPECT_EQ(log.at(2).time_us, 5000U);
}

TEST(EcuNode, CorruptAndFrozenFramesAreRejectedCountedAndNeverUsed) {
  Rig rig;
  rig.run_until_running();
  rig.sensors = false;
  const std::uint32_t rejected_before = rig.node.counters().frames_rejected;
  const std::uint32_t bad_crc_before = rig.node.dispatcher().codec_counters().decode_bad_crc;
  // Ten ticks of frames with a flipped payload bit: CRC mismatch.
  for (int k = 0; k < 10; ++k) {
    for (can::Frame f : rig.position_frames()) {
      f.data[3] ^= 0x10U;
      rig.node.receive(f, rig.now_us);
    }
    rig.tick();
  }
  EXPECT_EQ(rig.node.counters().frames_rejected - rejected_before, 30U);
  EXPECT_EQ(rig.node.dispatcher().codec_counters().decode_bad_crc - bad_crc_before, 30U);
  EXPECT_EQ(rig.state(), control::SystemState::kHold) << "ten ticks without a usable sample";
  // Now a frozen sender: one valid sample, then the same frames again and again.
  const auto frozen = rig.position_frames();
  for (const can::Frame& f : frozen) rig.node.receive(f, rig.now_us);
  rig.tick();
  const std::uint32_t repeated_before = rig.node.dispatcher().joint_positions().receiver(0).counters().repeated;
  const std::uint32_t rejected_mid = rig.node.counters().frames_rejected;
  for (int k = 0; k < 600; ++k) {
    for (const can::Frame& f : frozen) rig.node.receive(f, rig.now_us);
    rig.tick();
  }
  EXPECT_EQ(rig.node.counters().frames_rejected - rejected_mid, 3U * 600U);
  EXPECT_EQ(rig.node.dispatcher().joint_positions().receiver(0).counters().repeated - repeated_before, 600U);
  EXPECT_EQ(rig.state(), control::SystemState::kFault) << "a frozen counter is stale input";
  EXPECT_EQ(rig.node.output().fault.cause, control::FaultCause::kInputStale);
}

TEST(EcuNode, ResetRequestInASetPointClearsAFaultOnlyWithFreshData) {
  Rig rig;
  rig.plant.q = pose(0.3, 0.4, 0.2, 0.1, -0.1);
  rig.run_until_running();
  rig.sensors = false;
  rig.ticks_while(control::SystemState::kRun, 10000);
  rig.ticks_while(control::SystemState::kHold, 100000);
  ASSERT_EQ(rig.state(), control::SystemState::kFault);
  // No fresh joint data: the request is refused, the fault stays latched.
  rig.send_set_point(rig.plant.q, 1.0, 1, true);
  rig.tick();
  EXPECT_EQ(rig.state(), control::SystemState::kFault);
  EXPECT_EQ(rig.node.counters().reset_requests, 1U);
  EXPECT_EQ(rig.node.executive().fault_monitor().counters().resets_refused, 1U);
  // Fresh data alone does not clear it either.
  rig.sensors = true;
  for (int k = 0; k < 50; ++k) rig.tick();
  EXPECT_EQ(rig.state(), control::SystemState::kFault);
  // A reset with fresh data does: through INIT back to RUN, the cause gone.
  rig.send_set_point(rig.plant.q, 1.0, 1, true);
  rig.tick();
  EXPECT_EQ(rig.state(), control::SystemState::kInit);
  EXPECT_EQ(rig.node.executive().fault_monitor().counters().resets_accepted, 1U);
  rig.run_until_running();
  EXPECT_EQ(rig.node.output().fault.cause, control::FaultCause::kNone);
  for (int k = 0; k < 100; ++k) rig.tick();
  EXPECT_EQ(rig.boom_side.controller_status().value().fault_code & 0xFFU, 0U);
  EXPECT_EQ(rig.boom_side.controller_status().value().mode, can::ControllerMode::kActive);
}

TEST(EcuNode, ASetPointInInitIsRefusedAndSaidSoOnTheBus) {
  Rig rig;
  rig.send_set_point(pose(0.2, 0.3, 0.1, 0.0, 0.0), 2.0, 42);
  for (int k = 0; k < 20; ++k) rig.tick();
  EXPECT_EQ(rig.node.output().counters.set_points_refused, 1U);
  EXPECT_TRUE(rig.boom_side.envelope_status().value().set_point_refused);
  EXPECT_EQ(rig.boom_side.envelope_status().value().set_point_sequence, 42);
}

TEST(EcuNode, PaperFourJointBoomSettlesWithItsFileDefaults) {
  RigN<4> rig("config/paper_4joint.toml");
  VecN<double, 4> start;
  start << 0.785398, 0.261799, 0, 0;  // the paper's Simulation 2
  rig.plant.q = start;
  rig.run_until_running();
  VecN<double, 4> target;
  target << 0.785398, 0.261799, 0.523599, -0.3;
  VecN<double, 4> lo = VecN<double, 4>::Constant(1e9), hi = VecN<double, 4>::Constant(-1e9);
  for (int k = 0; k < 10000; ++k) {
    if (k % 100 == 0) rig.send_set_point(target, 3.0, 1);
    rig.tick();
    if (k >= 9000) {
      lo = lo.cwiseMin(rig.plant.q);
      hi = hi.cwiseMax(rig.plant.q);
    }
  }
  EXPECT_EQ(rig.state(), control::SystemState::kRun);
  EXPECT_LT((rig.plant.q - target).cwiseAbs().maxCoeff(), 0.002) << rig.plant.q.transpose();
  EXPECT_LT((hi - lo).maxCoeff(), 1e-4) << (hi - lo).transpose();
}

TEST(EcuNode, TwentyThousandClosedLoopTicksAllocateNothing) {
  Rig rig;
  rig.plant.q = pose(0, 0.261799, 0, 0, 0);
  std::size_t allocations = 0;
  {
    AllocationScope scope;
    for (int k = 0; k < 20000; ++k) {
      if (k % 100 == 0) rig.send_set_point(pose(0.5, 0.4, 0.2, 0.3, -0.2), 3.0, static_cast<std::uint8_t>(k / 5000));
      rig.tick();
    }
    allocations = scope.allocations();
  }
  EXPECT_EQ(allocations, 0U);
  EXPECT_EQ(rig.state(), control::SystemState::kRun);
  EXPECT_EQ(rig.node.counters().encode_errors, 0U);
}

// ---- Tip moves (TipSetPoint in, TipStatus out) ----

// The bucket tip in truck axes for joint positions q.
Vec3<double> tip_in_truck(const Model<double, 5>& boom, const VecN<double, 5>& q) {
  Data<double, 5> data;
  return boom.mount_position_m + boom.R_mount * tip_pose(boom, data, q).p0_m;
}

// 5.5 m from the turntable's axis at 0.3 rad off the truck's axis, 6.5 m above the
// ground: reached with a level platform (the tip-shape benchmark's first target).
Vec3<double> reachable_tip(const Rig& rig) {
  return rig.boom.mount_position_m +
         Vec3<double>(5.5 * std::cos(0.3), 5.5 * std::sin(0.3), -rig.truck.cg_height_m + 6.5 - rig.boom.mount_position_m.z());
}

// What the node's tip move does, seen on the bus and in its paths, tick by tick.
struct TipWatch {
  std::vector<can::TipState> states;  // each state TipStatus reported, in order, repeats dropped
  can::TipStatus<double> last{};
  int statuses = 0;
  int unit_ticks = 0;         // ticks with kTipWork
  int unit_ticks_costly = 0;  // ... that also took a costlier path (the allowance broken)
  int costly_ticks_while_working = 0;  // searching or planning, a costlier path: no unit
  ecu::TipMoveState before = ecu::TipMoveState::kIdle;  // after the tick before

  void after_tick(Rig& rig) {
    // The paths a tip unit must never share a tick with (ecu_node.hpp's allowance).
    using namespace ecu::tick_path;
    constexpr ecu::TickPaths kCostly = kSetPointAtRest | kReplanSearch | kTransition | kTruckSeeded |
                                       kPayloadUpdate | kOverloadCheck | kTelemetry | kStatus | kPayloadReport;
    const ecu::TickPaths p = rig.node.paths();
    const bool unit = (p & kTipWork) != 0U;
    unit_ticks += unit ? 1 : 0;
    unit_ticks_costly += unit && (p & kCostly) != 0U ? 1 : 0;
    // Working: searching or planning since the tick before, or asked on this one (a
    // request waits for a tick with room too).
    const ecu::TipMoveState now = rig.node.tip_move().report().state;
    const bool working = before == ecu::TipMoveState::kSearching || before == ecu::TipMoveState::kPlanning ||
                         (before == ecu::TipMoveState::kIdle && now != ecu::TipMoveState::kIdle);
    costly_ticks_while_working += working && (p & kCostly) != 0U ? 1 : 0;
    before = rig.node.tip_move().report().state;
    if (rig.boom_side.tip_status().poll(rig.now_us) == can::E2EStatus::kOk) {
      ++statuses;
      last = rig.boom_side.tip_status().value();
      if (states.empty() || states.back() != last.state) states.push_back(last.state);
    }
  }
};

TEST(EcuNodeTip, ATipSetPointMovesTheTipToTheTargetAndTipStatusReportsEachState) {
  Rig rig;
  rig.plant.q = pose(0, 0.261799, 0, 0, 0);
  rig.run_until_running();
  const Vec3<double> target = reachable_tip(rig);
  TipWatch watch;
  int k = 0;
  for (; k < 15000 && rig.node.tip_move().report().state != ecu::TipMoveState::kArrived; ++k) {
    if (k % 100 == 0) rig.send_tip_set_point(target, 4.0, 9);  // 10 Hz, one sequence
    rig.tick();
    watch.after_tick(rig);
    ASSERT_NE(rig.node.tip_move().report().state, ecu::TipMoveState::kRefused)
        << ecu::to_string(rig.node.tip_move().report().refusal);
  }
  ASSERT_EQ(rig.node.tip_move().report().state, ecu::TipMoveState::kArrived) << k << " ticks";
  const int arrived_after = k;
  // Arrived: the reference at the goal and every joint slower than settled_rate; the
  // tip is then about 3 cm off and settles over the next seconds. 6 s more at the last
  // waypoint, the operator's frames still coming.
  const double tip_error_at_arrival_m = (tip_in_truck(rig.boom, rig.plant.q) - target).norm();
  for (int j = 0; j < 6000; ++j, ++k) {
    if (k % 100 == 0) rig.send_tip_set_point(target, 4.0, 9);
    rig.tick();
    watch.after_tick(rig);
  }
  EXPECT_EQ(rig.state(), control::SystemState::kRun);
  EXPECT_EQ(rig.node.counters().tip_requests, 1U) << "repeats of one sequence are one request";
  // TipStatus: at once on every change of state, the sequence echoed.
  const std::vector<can::TipState> expected = {can::TipState::kSearching, can::TipState::kPlanning,
                                               can::TipState::kMoving, can::TipState::kArrived};
  EXPECT_EQ(watch.states, expected);
  EXPECT_EQ(watch.last.sequence, 9);
  EXPECT_EQ(watch.last.refusal, can::TipRefusal::kNone);
  EXPECT_EQ(watch.last.segments_left, 0);
  EXPECT_NE(watch.last.path, can::TipPath::kNone);
  EXPECT_GT(watch.last.min_load_ratio, 0.0);
  // The allowance: every unit of search and check on a tick without a costlier path,
  // and the units the telemetry and status slots took the room of, deferred.
  const std::uint32_t units = rig.node.tip_move().counters().units;
  EXPECT_GT(units, static_cast<std::uint32_t>(rig.node.tip_move().search().steps_total()));
  EXPECT_EQ(static_cast<std::uint32_t>(watch.unit_ticks), units) << "one unit a tick";
  EXPECT_EQ(watch.unit_ticks_costly, 0);
  EXPECT_GT(watch.costly_ticks_while_working, 0);
  EXPECT_EQ(rig.node.counters().tip_units_deferred, static_cast<std::uint32_t>(watch.costly_ticks_while_working));
  // The goal the search chose puts the tip on the target the node decoded (closed-form
  // inverse), which is the one sent to the wire's resolution (1e-5 m an axis) ...
  const VecN<double, 5> goal = rig.node.tip_move().report().q_goal;
  const Vec3<double> decoded = rig.node.tip_move().report().tip_truck_m;
  EXPECT_LT((decoded - target).cwiseAbs().maxCoeff(), 0.5e-5 + 1e-12);
  EXPECT_LT((tip_in_truck(rig.boom, goal) - decoded).norm(), 1e-9);
  EXPECT_LT((rig.node.executive().reference_target() - goal).cwiseAbs().maxCoeff(), 1e-12);
  // ... and the boom is there. Settled, the joints rest within a step or two of the
  // encoders (1e-5 rad or m) of the goal (1.4e-5 measured); the revolute joints are up
  // to about 8 m from the tip, where 1e-5 rad is 0.08 mm. The tip is 0.038 mm off
  // (6 s after the arrival); 0.2 mm allows 2.5 such steps, about 5 times the measured.
  const double tip_error_m = (tip_in_truck(rig.boom, rig.plant.q) - target).norm();
  std::printf("tip move: arrived after %d ticks (%u units), the tip %.3g m from the target then, %.3g m 6 s later "
              "(joints %.3g from the goal)\n",
              arrived_after, units, tip_error_at_arrival_m, tip_error_m, (rig.plant.q - goal).cwiseAbs().maxCoeff());
  EXPECT_LT((rig.plant.q - goal).cwiseAbs().maxCoeff(), 5e-5) << (rig.plant.q - goal).transpose();
  EXPECT_LT(tip_error_m, 2e-4);
}

TEST(EcuNodeTip, ATargetOutOfReachIsRefusedAsOutOfReach) {
  Rig rig;
  rig.plant.q = pose(0, 0.261799, 0, 0, 0);
  rig.run_until_running();
  const Vec3<double> far = rig.boom.mount_position_m + Vec3<double>(25.0, 0.0, 4.0);
  TipWatch watch;
  for (int k = 0; k < 1000; ++k) {
    if (k % 100 == 0) rig.send_tip_set_point(far, 4.0, 3);
    rig.tick();
    watch.after_tick(rig);
  }
  EXPECT_EQ(rig.node.tip_move().report().state, ecu::TipMoveState::kRefused);
  const std::vector<can::TipState> expected = {can::TipState::kSearching, can::TipState::kRefused};
  EXPECT_EQ(watch.states, expected);
  EXPECT_EQ(watch.last.refusal, can::TipRefusal::kOutOfReach);
  EXPECT_EQ(watch.last.sequence, 3);
  EXPECT_EQ(rig.node.tip_move().counters().waypoints_issued, 0U);
  EXPECT_EQ(rig.node.output().counters.set_points_accepted, 0U) << "the boom stays where it was";
  EXPECT_EQ(watch.unit_ticks_costly, 0);
}

TEST(EcuNodeTip, ASetPointMidMoveSupersedesTheTipMove) {
  Rig rig;
  rig.plant.q = pose(0, 0.261799, 0, 0, 0);
  rig.run_until_running();
  const Vec3<double> target = reachable_tip(rig);
  TipWatch watch;
  int k = 0;
  for (; k < 5000 && rig.node.tip_move().counters().waypoints_issued == 0; ++k) {
    if (k % 100 == 0) rig.send_tip_set_point(target, 4.0, 1);
    rig.tick();
    watch.after_tick(rig);
  }
  ASSERT_EQ(rig.node.tip_move().report().state, ecu::TipMoveState::kMoving);
  for (int j = 0; j < 500; ++j, ++k) {  // half a second into the move
    if (k % 100 == 0) rig.send_tip_set_point(target, 4.0, 1);
    rig.tick();
    watch.after_tick(rig);
  }
  ASSERT_EQ(rig.node.tip_move().report().state, ecu::TipMoveState::kMoving);
  const VecN<double, 5> joint_target = pose(0.2, 0.4, 0.2, 0.1, -0.1);
  for (int j = 0; j < 6000; ++j, ++k) {
    if (k % 100 == 0) {
      rig.send_tip_set_point(target, 4.0, 1);  // the operator's tip frames still come, the same sequence
      rig.send_set_point(joint_target, 3.0, 5);
    }
    rig.tick();
    watch.after_tick(rig);
  }
  EXPECT_EQ(rig.node.tip_move().report().state, ecu::TipMoveState::kRefused);
  EXPECT_EQ(watch.last.state, can::TipState::kRefused);
  EXPECT_EQ(watch.last.refusal, can::TipRefusal::kSuperseded);
  const std::vector<can::TipState> expected = {can::TipState::kSearching, can::TipState::kPlanning,
                                               can::TipState::kMoving, can::TipState::kRefused};
  EXPECT_EQ(watch.states, expected);
  EXPECT_EQ(rig.node.counters().tip_requests, 1U);
  // The joint set point took over: no waypoint after it, the boom at its target.
  EXPECT_EQ(rig.node.tip_move().counters().waypoints_issued, 1U);
  EXPECT_LT((rig.plant.q - joint_target).cwiseAbs().maxCoeff(), 0.002) << rig.plant.q.transpose();
  EXPECT_EQ(watch.unit_ticks_costly, 0);
}

// ---- The chassis tilt sensor (SSI2) ----

// A rig whose boom stands on a rigid base rolled by `roll_rad` (ISO 8855: left side
// up), with the tilt sensor reading the same (or, without one, the ECU assuming level
// ground). Returns the largest joint error from the held pose after 4 s.
double held_pose_error_on_a_roll(double roll_rad, bool tilt_sensor) {
  Rig rig;
  if (!tilt_sensor) {
    ecu::TiltSensorSetup none = rig.tilt_setup;
    none.present = false;
    EXPECT_TRUE(rig.node.set_tilt_sensor(none));
    EXPECT_EQ(rig.node.configure(rig.boom, rig.truck, rig.ecfg, rig.addr, rig.now_us), ecu::ExecutiveConfigError::kOk);
    rig.tilt = false;
  }
  rig.plant.base.gravity_mps2 = gravity_in_frame0(rig.boom.gravity_mps2, roll_rad, 0.0, rig.boom.mount_yaw_rad);
  rig.tilt_roll_rad = roll_rad;
  // Turntable over the side, booms out: gravity along the roll loads every joint.
  const VecN<double, 5> held = pose(1.5708, 0.5, 0.3, 0.6, -0.3);
  rig.plant.q = held;
  rig.run_until_running();
  for (int k = 0; k < 4000; ++k) {
    if (k % 100 == 0) rig.send_set_point(held, 0.0, 1);
    rig.tick();
  }
  EXPECT_EQ(rig.state(), control::SystemState::kRun);
  return (rig.plant.q - held).cwiseAbs().maxCoeff();
}

TEST(EcuNodeTilt, OnAFiveDegreeRollTheBoomHoldsItsPoseOnlyWithTheTiltSensor) {
  const double roll = 5.0 * can::ssi2::kRadPerDeg;
  const double with_sensor = held_pose_error_on_a_roll(roll, true);
  const double level_assumed = held_pose_error_on_a_roll(roll, false);
  std::printf("held-pose error on a 5 deg roll: %.3g rad with the tilt sensor, %.3g rad level assumed\n",
              with_sensor, level_assumed);
  EXPECT_LT(with_sensor, 2e-4) << "gravity compensated along the measured attitude";
  EXPECT_GT(level_assumed, 10 * with_sensor) << "gravity compensated as if level";
  EXPECT_GT(level_assumed, 2e-3);
  // Level ground: both the same (the sensor adds nothing there).
  EXPECT_NEAR(held_pose_error_on_a_roll(0.0, true), held_pose_error_on_a_roll(0.0, false), 1e-6);
}

TEST(EcuNodeTilt, RollAndPitchReachTheExecutiveInTruckAxesWithTheirSigns) {
  Rig rig;
  rig.tilt_roll_rad = 0.04;    // left side up
  rig.tilt_pitch_rad = -0.03;  // nose up: +0.03 on the wire (SAE J670)
  can::SlopeSensor2 wire;
  ASSERT_EQ(can::decode_ssi2(rig.tilt_frame(), wire), can::Ssi2Status::kOk);
  EXPECT_NEAR(wire.pitch_rad, 0.03, 1e-6) << "J670: nose up positive";
  EXPECT_NEAR(wire.roll_rad, 0.04, 1e-6);
  rig.run_until_running();
  const ecu::TickInput<double, 5>& in = rig.node.input();
  EXPECT_TRUE(in.attitude_measured);
  EXPECT_TRUE(in.attitude_valid);
  EXPECT_NEAR(in.chassis_roll_rad, 0.04, 1e-6);
  EXPECT_NEAR(in.chassis_pitch_rad, -0.03, 1e-6);
  const ecu::EcuNodeCounters& c = rig.node.counters();
  EXPECT_EQ(c.tilt_frames, rig.tilt_frames_sent);
  EXPECT_EQ(c.tilt_frames_accepted, rig.tilt_frames_sent);
  EXPECT_EQ(c.tilt_frames_rejected + c.tilt_frames_ignored + c.attitude_invalid_ticks, 0U);
  EXPECT_EQ(c.frames_ignored, 0U) << "SSI2 is the node's, not a foreign frame";
}

TEST(EcuNodeTilt, WithoutAnSsi2FrameTheNodeStaysInInitAndBlamesTheAttitude) {
  Rig rig;
  rig.tilt = false;
  const std::uint32_t timeout = rig.ecfg.fault.startup_timeout_ticks;
  for (std::uint32_t k = 1; k < timeout; ++k) {
    rig.tick();
    ASSERT_EQ(rig.state(), control::SystemState::kInit) << "tick " << k;
    ASSERT_EQ(rig.actuator_mode, can::CommandMode::kDisabled);
  }
  rig.tick();
  EXPECT_EQ(rig.state(), control::SystemState::kFault);
  EXPECT_EQ(rig.node.output().fault.cause, control::FaultCause::kAttitudeInvalid);
  EXPECT_EQ(rig.node.counters().attitude_invalid_ticks, timeout);
}

TEST(EcuNodeTilt, ATruckWithoutTheSensorRunsOnLevelGroundAndIgnoresSsi2) {
  Rig rig;
  ecu::TiltSensorSetup none = rig.tilt_setup;
  none.present = false;
  ASSERT_TRUE(rig.node.set_tilt_sensor(none));
  ASSERT_EQ(rig.node.configure(rig.boom, rig.truck, rig.ecfg, rig.addr, rig.now_us), ecu::ExecutiveConfigError::kOk);
  rig.tilt_roll_rad = 0.1;  // a sensor the ECU is told is not there
  rig.run_until_running();
  EXPECT_FALSE(rig.node.input().attitude_measured);
  EXPECT_EQ(rig.node.counters().tilt_frames_ignored, rig.tilt_frames_sent);
  EXPECT_EQ(rig.node.counters().attitude_invalid_ticks, 0U);
  EXPECT_EQ(rig.node.tilt_sensor().counters().frames, 0U);
  // An invalid receiver configuration is refused and changes nothing.
  ecu::TiltSensorSetup bad = rig.tilt_setup;
  bad.receiver.timeout_us = 0;
  EXPECT_FALSE(rig.node.set_tilt_sensor(bad));
  EXPECT_FALSE(rig.node.tilt_setup().present);
}

// What breaks the tilt sensor in a case below, from the tick it starts.
enum class TiltBreak { kSilence, kNotFunctional, kJump, kNotAvailable, kForeignSender };

std::string tilt_break_name(TiltBreak b) {
  switch (b) {
    case TiltBreak::kSilence: return "Silence";
    case TiltBreak::kNotFunctional: return "NotFunctional";
    case TiltBreak::kJump: return "Jump";
    case TiltBreak::kNotAvailable: return "NotAvailable";
    case TiltBreak::kForeignSender: return "ForeignSender";
  }
  return "?";
}

class TiltFault : public ::testing::TestWithParam<TiltBreak> {};

// Each fault of the tilt sensor: RUN -> HOLD with cause kAttitudeInvalid once the
// attitude has been invalid for hold_after (counted from the timeout when its frames
// stop, or come from a foreign sender; from the first bad frame otherwise), the
// valves holding the boom; FAULT with the same cause hold_max_ticks later. A jump
// that stays is taken once the allowed rate (20 deg/s) over the time since the last
// accepted frame covers it: a step a real chassis could have made; RUN again then.
TEST_P(TiltFault, HoldsWithinTheConfiguredTimeThenFaultsWithTheAttitudeAsCause) {
  Rig rig;
  rig.plant.q = pose(0.3, 0.4, 0.2, 0.1, -0.1);
  rig.run_until_running();
  while (rig.now_us != rig.next_tilt_us) rig.tick();
  rig.tick();  // the last good frame
  const std::uint64_t last_good_us = rig.now_us - 1000;
  switch (GetParam()) {
    case TiltBreak::kSilence: rig.tilt = false; break;
    case TiltBreak::kNotFunctional: rig.tilt_fom = can::FigureOfMerit::kDegraded; break;
    case TiltBreak::kJump: rig.tilt_roll_rad += 0.1; break;  // 10 rad/s over one 10 ms period
    case TiltBreak::kNotAvailable: rig.tilt_roll_not_available = true; break;
    case TiltBreak::kForeignSender: rig.tilt_setup.receiver.source_address ^= 0x01U; break;
  }
  const control::FaultConfig& fc = rig.ecfg.fault;
  const std::uint64_t hold_after = fc.attitude_stale_after_ticks;
  ASSERT_EQ(hold_after, 30U) << "[sensors.tilt] hold_after = 0.03 s at 1 kHz";
  const bool stops = GetParam() == TiltBreak::kSilence || GetParam() == TiltBreak::kForeignSender;
  const std::uint64_t first_invalid_us =
      stops ? last_good_us + rig.tilt_setup.receiver.timeout_us : last_good_us + can::kSsi2Period_us;
  rig.ticks_while(control::SystemState::kRun, 200);
  ASSERT_EQ(rig.state(), control::SystemState::kHold);
  const std::uint64_t held_at_us = rig.now_us - 1000;
  EXPECT_EQ(held_at_us, first_invalid_us + 1000 * (hold_after - 1)) << "on the hold_after-th invalid tick";
  EXPECT_EQ(rig.node.output().fault.cause, control::FaultCause::kAttitudeInvalid) << "reported from the HOLD";
  EXPECT_EQ(rig.actuator_mode, can::CommandMode::kHold);
  for (int k = 0; k < 150; ++k) rig.tick();  // the next 10 Hz status
  EXPECT_EQ(rig.boom_side.controller_status().value().fault_code & 0xFFU, 10U);
  EXPECT_EQ(rig.boom_side.controller_status().value().mode, can::ControllerMode::kDegraded);
  rig.ticks_while(control::SystemState::kHold, 100000);
  if (GetParam() == TiltBreak::kJump) {
    EXPECT_EQ(rig.state(), control::SystemState::kRun);
    const double covered_s = 0.1 / rig.tilt_setup.receiver.max_rate_radps;  // 0.29 s
    EXPECT_NEAR(static_cast<double>(rig.now_us - last_good_us) * 1e-6, covered_s, 0.02);
    EXPECT_NEAR(rig.node.input().chassis_roll_rad, 0.1, 1e-6);
  } else {
    EXPECT_EQ(rig.state(), control::SystemState::kFault);
    EXPECT_EQ(rig.node.output().fault.cause, control::FaultCause::kAttitudeInvalid);
  }
  EXPECT_EQ(rig.node.executive().fault_monitor().counters().attitude_holds, 1U);
  const ecu::EcuNodeCounters& c = rig.node.counters();
  EXPECT_GT(c.attitude_invalid_ticks, hold_after);
  const can::TiltCounters& tc = rig.node.tilt_sensor().counters();
  switch (GetParam()) {
    case TiltBreak::kSilence: EXPECT_EQ(tc.timeout_events, 1U); break;
    case TiltBreak::kNotFunctional: EXPECT_GE(tc.not_fully_functional, 3U); break;
    case TiltBreak::kJump: EXPECT_GE(tc.implausible_rate, 3U); break;
    case TiltBreak::kNotAvailable: EXPECT_GE(tc.not_available, 3U); break;
    case TiltBreak::kForeignSender: EXPECT_GE(tc.foreign_source, 3U); break;
  }
  EXPECT_EQ(c.tilt_frames, c.tilt_frames_accepted + c.tilt_frames_rejected + c.tilt_frames_ignored);
  EXPECT_EQ(c.tilt_frames_rejected > 0, !stops);
}

INSTANTIATE_TEST_SUITE_P(EcuNodeTilt, TiltFault,
                         ::testing::Values(TiltBreak::kSilence, TiltBreak::kNotFunctional, TiltBreak::kJump,
                                           TiltBreak::kNotAvailable, TiltBreak::kForeignSender),
                         [](const ::testing::TestParamInfo<TiltBreak>& p) { return tilt_break_name(p.param); });

TEST(EcuNodeTilt, TwoBadFramesDoNotHoldAndTheSensorsReturnResumesRun) {
  Rig rig;
  rig.plant.q = pose(0.3, 0.4, 0.2, 0.1, -0.1);
  rig.run_until_running();
  // Two frames with a degraded figure of merit: 20 invalid ticks, fewer than hold_after.
  while (rig.now_us != rig.next_tilt_us) rig.tick();
  rig.tilt_fom = can::FigureOfMerit::kDegraded;
  for (int k = 0; k < 20; ++k) rig.tick();
  rig.tilt_fom = can::FigureOfMerit::kFullyFunctional;
  for (int k = 0; k < 100; ++k) rig.tick();
  EXPECT_EQ(rig.state(), control::SystemState::kRun);
  EXPECT_EQ(rig.node.counters().attitude_invalid_ticks, 20U);
  // Silent long enough to hold, then back: RUN again after recover_valid_ticks of
  // valid joints and attitude.
  rig.tilt = false;
  rig.ticks_while(control::SystemState::kRun, 1000);
  ASSERT_EQ(rig.state(), control::SystemState::kHold);
  for (int k = 0; k < 50; ++k) rig.tick();
  while (rig.now_us != rig.next_tilt_us) rig.tick();
  rig.tilt = true;
  const std::uint64_t to_run = rig.ticks_while(control::SystemState::kHold, 1000);
  EXPECT_EQ(rig.state(), control::SystemState::kRun);
  EXPECT_EQ(to_run, rig.ecfg.fault.recover_valid_ticks);
  EXPECT_EQ(rig.node.executive().fault_monitor().counters().recoveries, 1U);
}

}  // namespace
}  // namespace boomrt::test
