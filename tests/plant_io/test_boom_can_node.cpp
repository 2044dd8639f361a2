// The boom's CAN node against core's own ECU side: the frames it publishes are
// judged by core's RxDispatcher (as boomrt-ecu judges them), the commands it takes
// come from core's encode_all, and each injected fault shows the ECU exactly what
// it promises, from its start time to its end time.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "alloc_counter.hpp"
#include "boomrt/can/rx_dispatcher.hpp"
#include "boomrt/sim/boom_can_node.hpp"
#include "boomrt/sim/joint_sensors.hpp"

namespace {

using namespace boomrt;
using can::CanAddressing;
using can::CommandMode;
using sim::ActuatorMode;
using can::E2EStatus;
using sim::BoomCanNode;
using sim::FaultKind;
using sim::FaultWindow;
using Node = BoomCanNode<5>;
using Set = can::MessageSet<double, 5>;
using Vec5 = VecN<double, 5>;

constexpr std::uint64_t kPeriod_us = 1000;
constexpr std::uint64_t kCommandTimeout_us = 20000;

Vec5 pose(std::uint64_t t_us) {
  Vec5 q;
  const double t = static_cast<double>(t_us) * 1e-6;
  q << 0.5 + 0.1 * t, 0.261799, -0.2 + 0.05 * t, 0.3, 0.1;
  return q;
}

// The node and the ECU's receiving side on one simulated wire.
class BoomNodeVsEcu : public ::testing::Test {
 protected:
  void SetUp() override {
    node.configure(addr, kCommandTimeout_us, 0);
    ecu.configure(addr, can::RxConfig{}, 0);
  }

  // One period: the boom publishes q, the ECU dispatches every frame; returns the
  // E2E status of each JointPositions frame (empty when none was sent).
  std::vector<E2EStatus> period(std::uint64_t now_us, const Vec5& q) {
    Node::TxFrames tx;
    node.publish(now_us, q, tx);
    std::vector<E2EStatus> st;
    for (std::size_t i = 0; i < tx.count; ++i) {
      const can::DispatchResult r = ecu.dispatch(tx.frames[i], now_us);
      if (r.kind == can::MessageKind::kJointPositions) st.push_back(r.e2e);
      if (r.kind == can::MessageKind::kBoomHeartbeat) ++heartbeats;
    }
    return st;
  }

  // Runs periods [from, to) and returns the positions poll result of each.
  std::vector<E2EStatus> run(std::uint64_t from_us, std::uint64_t to_us) {
    std::vector<E2EStatus> polls;
    for (std::uint64_t t = from_us; t < to_us; t += kPeriod_us) {
      period(t, pose(t));
      polls.push_back(ecu.joint_positions().poll(t));
    }
    return polls;
  }

  CanAddressing addr{};
  Node node;
  can::RxDispatcher<double, 5> ecu;
  int heartbeats = 0;
};

void expect_all(const std::vector<E2EStatus>& got, E2EStatus want, const char* what) {
  ASSERT_FALSE(got.empty()) << what;
  for (E2EStatus s : got) EXPECT_EQ(s, want) << what << ": " << can::to_string(s);
}

TEST_F(BoomNodeVsEcu, PositionsDecodeToTheQuantisedValuesAndHeartbeatIsTenHertz) {
  sim::SensorConfig<5> sc;
  sc.quantum = {6.283185307179586 / 65536.0, 1e-4, 1e-4, 5e-4, 1e-3};
  sc.noise_std = {2e-4, 2e-4, 2e-4, 1e-3, 1e-3};
  sim::JointSensors<5> sensors;
  ASSERT_TRUE(sensors.configure(sc));
  sensors.reset(pose(0));
  std::vector<std::uint64_t> hb_times;
  for (std::uint64_t t = 0; t < 1000000; t += kPeriod_us) {
    const Vec5 m = sensors.measure(pose(t));
    Node::TxFrames tx;
    node.publish(t, m, tx);
    ASSERT_EQ(tx.count, t % 100000 == 0 ? 4U : 3U) << "3 position frames, a heartbeat at 10 Hz";
    for (std::size_t i = 0; i < tx.count; ++i) {
      const can::DispatchResult r = ecu.dispatch(tx.frames[i], t);
      ASSERT_TRUE(can::usable(r.e2e)) << "frame " << i << " at " << t;
      if (r.kind == can::MessageKind::kBoomHeartbeat) hb_times.push_back(t);
    }
    ASSERT_EQ(ecu.joint_positions().poll(t), E2EStatus::kOk);
    const auto& got = ecu.joint_positions().value().position_rad_or_m;
    for (int i = 0; i < 5; ++i) {
      // The wire's own 1e-6 step on top of the encoder's: at most half of it.
      ASSERT_NEAR(got[static_cast<std::size_t>(i)], m[i], 0.5e-6 + 1e-12) << "joint " << i;
    }
  }
  ASSERT_EQ(hb_times.size(), 10U);
  for (std::size_t k = 0; k < hb_times.size(); ++k) EXPECT_EQ(hb_times[k], 100000U * k);
  EXPECT_EQ(ecu.boom_heartbeat().value().state, can::NodeState::kOperational);
  EXPECT_EQ(ecu.boom_heartbeat().value().uptime_ms, 900U);
  EXPECT_EQ(node.counters().position_samples_sent, 1000U);
  EXPECT_EQ(node.counters().position_frames_sent, 3000U);
  EXPECT_EQ(node.counters().heartbeats_sent, 10U);
  EXPECT_EQ(ecu.joint_positions().receiver(0).counters().ok, 1000U);
}

TEST_F(BoomNodeVsEcu, HeartbeatStaysOnItsAbsoluteGridWhenPeriodsAreLate) {
  // Periods at 0, 100.7 ms, 250 ms, 299.9 ms, 300 ms: heartbeats at 0, 100.7, 250, 300.
  int sent = 0;
  for (std::uint64_t t : {0ULL, 100700ULL, 250000ULL, 299900ULL, 300000ULL}) {
    Node::TxFrames tx;
    node.publish(t, pose(t), tx);
    const bool hb = tx.count == 4;
    EXPECT_EQ(hb, t != 299900ULL) << t;
    sent += hb ? 1 : 0;
  }
  EXPECT_EQ(sent, 4);
}

TEST_F(BoomNodeVsEcu, SensorSilenceTimesTheEcuOut) {
  ASSERT_TRUE(node.add_fault({FaultKind::kSensorSilence, 100000, 200000, 0, 0}));
  const std::vector<E2EStatus> polls = run(0, 300000);
  // Last frame at 99 ms; the ECU's 10 ms control timeout fires at 109 ms.
  for (std::size_t k = 0; k < polls.size(); ++k) {
    const std::uint64_t t = k * kPeriod_us;
    const E2EStatus want = t < 100000   ? E2EStatus::kOk
                           : t < 109000 ? E2EStatus::kNoNewData
                           : t < 200000 ? E2EStatus::kTimeout
                                        : E2EStatus::kOk;
    ASSERT_EQ(polls[k], want) << "t = " << t << " us: " << can::to_string(polls[k]);
  }
  EXPECT_EQ(node.counters().silent_periods, 100U);
  EXPECT_EQ(ecu.joint_positions().receiver(0).counters().timeout_events, 1U);
  // Silent means silent: no heartbeat at 100 ms either (0, 200, 300 ms slots... and 200 is sent).
  EXPECT_EQ(heartbeats, 2);  // 0 ms and 200 ms; 100 ms fell in the silence
}

TEST_F(BoomNodeVsEcu, FrozenCounterIsRepeatedAtTheEcu) {
  ASSERT_TRUE(node.add_fault({FaultKind::kFrozenCounter, 50000, 60000, 0, 0}));
  run(0, 50000);
  for (std::uint64_t t = 50000; t < 60000; t += kPeriod_us) {
    expect_all(period(t, pose(t)), E2EStatus::kRepeated, "frozen");
    // The data never reach the ECU's value: still the sample of 49 ms.
    EXPECT_EQ(ecu.joint_positions().value_time_us(), 49000U);
  }
  expect_all(period(60000, pose(60000)), E2EStatus::kOk, "after the window");
  EXPECT_EQ(ecu.joint_positions().receiver(1).counters().repeated, 10U);
  EXPECT_EQ(node.counters().faulted_samples, 10U);
}

TEST_F(BoomNodeVsEcu, CounterJumpsAreLostFramesOrWrongSequence) {
  ASSERT_TRUE(node.add_fault({FaultKind::kCounterJump, 10000, 11000, 0, 1}));   // delta 2
  ASSERT_TRUE(node.add_fault({FaultKind::kCounterJump, 20000, 21000, 0, 5}));   // delta 6
  run(0, 10000);
  expect_all(period(10000, pose(10000)), E2EStatus::kOkSomeLost, "skip 1");
  EXPECT_EQ(ecu.joint_positions().receiver(0).counters().lost_frames, 1U);
  EXPECT_EQ(ecu.joint_positions().value_time_us(), 10000U) << "ok-some-lost data are used";
  run(11000, 20000);
  expect_all(period(20000, pose(20000)), E2EStatus::kWrongSequence, "skip 5");
  EXPECT_EQ(ecu.joint_positions().value_time_us(), 19000U) << "wrong-sequence data are not";
  expect_all(period(21000, pose(21000)), E2EStatus::kOk, "resynchronised after the window");
  for (unsigned k = 0; k < 3; ++k) {
    EXPECT_EQ(ecu.joint_positions().receiver(k).counters().wrong_sequence, 1U);
    EXPECT_EQ(ecu.joint_positions().receiver(k).counters().ok_some_lost, 1U);
  }
}

TEST_F(BoomNodeVsEcu, CrcCorruptionIsBadCrcAtTheEcu) {
  ASSERT_TRUE(node.add_fault({FaultKind::kCrcCorruption, 5000, 8000, 0, 0}));
  run(0, 5000);
  for (std::uint64_t t = 5000; t < 8000; t += kPeriod_us) {
    Node::TxFrames tx;
    node.publish(t, pose(t), tx);
    for (std::size_t i = 0; i < 3; ++i) {
      const can::DispatchResult r = ecu.dispatch(tx.frames[i], t);
      EXPECT_EQ(r.decode, can::DecodeStatus::kBadCrc);
      EXPECT_EQ(r.e2e, E2EStatus::kBadCrc);
      // Exactly one bit of the CRC byte differs from the correct CRC.
      const std::uint8_t good = can::e2e_crc(can::data_id(Set::Positions::kSpec, static_cast<unsigned>(i)),
                                             tx.frames[i].data);
      EXPECT_EQ(good ^ tx.frames[i].data[0], 0x01);
    }
  }
  // The sender's counter ran on under the corrupt frames: 3 samples unseen -> delta 4,
  // beyond the ECU's max_delta_counter 2, then the ECU resynchronises.
  expect_all(period(8000, pose(8000)), E2EStatus::kWrongSequence, "delta 4 after the window");
  expect_all(period(9000, pose(9000)), E2EStatus::kOk, "resynchronised");
  EXPECT_EQ(ecu.joint_positions().receiver(2).counters().crc_mismatch, 3U);
}

TEST_F(BoomNodeVsEcu, AngleJumpPassesE2EWithTheJumpedValue) {
  ASSERT_TRUE(node.add_fault({FaultKind::kAngleJump, 30000, 32000, 2, 0.35}));
  run(0, 30000);
  for (std::uint64_t t = 30000; t < 33000; t += kPeriod_us) {
    expect_all(period(t, pose(t)), E2EStatus::kOk, "angle jump");
    const double want = pose(t)[2] + (t < 32000 ? 0.35 : 0.0);
    EXPECT_NEAR(ecu.joint_positions().value().position_rad_or_m[2], want, 0.5e-6 + 1e-12) << t;
    EXPECT_NEAR(ecu.joint_positions().value().position_rad_or_m[1], pose(t)[1], 0.5e-6 + 1e-12);
  }
}

TEST_F(BoomNodeVsEcu, CommandFloodComesFromAForeignSourceOnTheCommandId) {
  ASSERT_TRUE(node.add_fault({FaultKind::kCommandFlood, 1000, 3000, 0, 7}));
  Node::TxFrames tx;
  node.flood_frames(0, tx);
  EXPECT_EQ(tx.count, 0U) << "before the window";
  node.flood_frames(1000, tx);
  ASSERT_EQ(tx.count, 7U);
  const std::uint8_t sa = node.flood_source_address();
  EXPECT_NE(sa, addr.ecu_source_address);
  EXPECT_NE(sa, addr.boom_sensor_source_address);
  EXPECT_NE(sa, addr.operator_source_address);
  EXPECT_FALSE(node.set_flood_source_address(addr.operator_source_address));
  EXPECT_FALSE(node.set_flood_source_address(addr.ecu_source_address));
  for (std::size_t i = 0; i < tx.count; ++i) {
    const can::J1939Id id = can::parse_id(tx.frames[i].id);
    EXPECT_EQ(id.source_address, sa);
    EXPECT_EQ(can::message_kind<5>(id.pdu_specific()), can::MessageKind::kJointCommands);
    EXPECT_EQ(id.priority, Set::Commands::kSpec.priority);
    const can::DispatchResult r = ecu.dispatch(tx.frames[i], 1000);
    EXPECT_EQ(r.kind, can::MessageKind::kNone) << "the ECU's dispatcher refuses it";
    node.receive(tx.frames[i], 1000);  // the boom's actuators see the flood too
  }
  EXPECT_EQ(ecu.counters().foreign_source, 7U);
  EXPECT_EQ(node.counters().command_foreign_source, 7U);
  EXPECT_EQ(node.command(1000).mode, ActuatorMode::kHold) << "never driven by the flood";
  node.flood_frames(3000, tx);
  EXPECT_EQ(tx.count, 0U) << "after the window";
  EXPECT_EQ(node.counters().flood_frames_sent, 7U);
}

TEST_F(BoomNodeVsEcu, BusDownAndEcuStallAreReportedNotApplied) {
  ASSERT_TRUE(node.add_fault({FaultKind::kBusDown, 10000, 20000, 0, 0}));
  ASSERT_TRUE(node.add_fault({FaultKind::kEcuStall, 15000, 16000, 0, 0}));
  EXPECT_FALSE(node.fault_active(FaultKind::kBusDown, 9999));
  EXPECT_TRUE(node.fault_active(FaultKind::kBusDown, 10000));
  EXPECT_TRUE(node.fault_active(FaultKind::kBusDown, 19999));
  EXPECT_FALSE(node.fault_active(FaultKind::kBusDown, 20000));
  EXPECT_TRUE(node.fault_active(FaultKind::kEcuStall, 15500));
  EXPECT_FALSE(node.fault_active(FaultKind::kEcuStall, 16000));
  EXPECT_FALSE(node.fault_active(FaultKind::kSensorSilence, 15500));
  expect_all(period(15000, pose(15000)), E2EStatus::kOk, "frames unchanged");
}

TEST_F(BoomNodeVsEcu, FaultWindowsStartAndEndAtTheirTimes) {
  // A one-period CRC fault at [7 ms, 8 ms) hits exactly the 7 ms sample.
  ASSERT_TRUE(node.add_fault({FaultKind::kCrcCorruption, 7000, 8000, 0, 0}));
  // A silence from 12.5 ms to 14 ms: the 13 ms sample only.
  ASSERT_TRUE(node.add_fault({FaultKind::kSensorSilence, 12500, 14000, 0, 0}));
  for (std::uint64_t t = 0; t < 20000; t += kPeriod_us) {
    const std::vector<E2EStatus> st = period(t, pose(t));
    if (t == 13000) {
      EXPECT_TRUE(st.empty()) << t;
    } else if (t == 7000) {
      expect_all(st, E2EStatus::kBadCrc, "7 ms");
    } else if (t == 8000) {
      expect_all(st, E2EStatus::kOkSomeLost, "8 ms: the corrupt sample counts as lost");
    } else if (t == 14000) {
      expect_all(st, E2EStatus::kOk, "14 ms: a silent sensor's sequence resumes where it stopped");
    } else {
      expect_all(st, E2EStatus::kOk, "outside the windows");
    }
  }
}

// ECU -> boom: commands and telemetry.
class EcuToBoom : public ::testing::Test {
 protected:
  void SetUp() override { node.configure(addr, kCommandTimeout_us, 0); }

  std::array<can::Frame, 3> command_frames(const can::JointCommands<double, 5>& c, std::uint8_t counter) {
    std::array<can::Frame, 3> f{};
    EXPECT_EQ(can::encode_all<Set::Commands>(c, counter, addr, f), can::EncodeStatus::kOk);
    return f;
  }

  static can::JointCommands<double, 5> effort(double base) {
    can::JointCommands<double, 5> c;
    c.mode = CommandMode::kEffort;
    c.effort_Nm_or_N = {base, -2.0 * base, 3.3, -4000.5, 0.7};
    return c;
  }

  CanAddressing addr{};
  Node node;
};

TEST_F(EcuToBoom, CommandsFromCoreEncoderAreDecodedAndTimeOutToHold) {
  EXPECT_EQ(node.command(0).mode, ActuatorMode::kHold) << "no command yet";
  const auto frames = command_frames(effort(12345.6), 0);
  node.receive(frames[0], 1000);
  node.receive(frames[1], 1000);
  EXPECT_EQ(node.command(1000).mode, ActuatorMode::kHold) << "incomplete sample not taken";
  node.receive(frames[2], 1000);
  const auto c = node.command(1000);
  ASSERT_EQ(c.mode, ActuatorMode::kEffort);
  const auto want = effort(12345.6).effort_Nm_or_N;
  for (std::size_t j = 0; j < 5; ++j) EXPECT_NEAR(c.effort_Nm_or_N[j], want[j], 0.05 + 1e-9) << j;
  EXPECT_EQ(node.counters().command_samples, 1U);
  EXPECT_EQ(node.counters().command_frames_ok, 3U);
  // Valid until 1000 + 20000 us, then the actuators hold.
  EXPECT_EQ(node.command(20999).mode, ActuatorMode::kEffort);
  const auto held = node.command(21000);
  EXPECT_EQ(held.mode, ActuatorMode::kHold);
  for (double e : held.effort_Nm_or_N) EXPECT_EQ(e, 0.0);
  // publish() records the entry into timeout once, and every period in it.
  Node::TxFrames tx;
  for (std::uint64_t t = 19000; t < 25000; t += 1000) node.publish(t, Vec5::Zero(), tx);
  EXPECT_EQ(node.counters().command_timeouts, 1U);
  EXPECT_EQ(node.counters().command_timeout_periods, 4U);  // 21, 22, 23, 24 ms
  // A new command lifts the hold.
  for (const auto& f : command_frames(effort(1.0), 1)) node.receive(f, 25000);
  EXPECT_EQ(node.command(25000).mode, ActuatorMode::kEffort);
  node.publish(25000, Vec5::Zero(), tx);
  EXPECT_FALSE(node.command_timed_out(25000));
}

TEST_F(EcuToBoom, StartupWithoutEcuHoldsAndCountsOneTimeout) {
  Node::TxFrames tx;
  for (std::uint64_t t = 0; t < 50000; t += 1000) {
    node.publish(t, Vec5::Zero(), tx);
    EXPECT_EQ(node.command(t).mode, ActuatorMode::kHold);
  }
  EXPECT_EQ(node.counters().command_timeouts, 1U);
  EXPECT_EQ(node.counters().command_timeout_periods, 30U);  // from 20 ms on
}

TEST_F(EcuToBoom, CorruptForeignRepeatedAndOutOfRangeCommandsAreRejectedAndCounted) {
  for (const auto& f : command_frames(effort(100.0), 3)) node.receive(f, 1000);
  ASSERT_EQ(node.command(1000).mode, ActuatorMode::kEffort);

  // A CRC bit flipped in every frame of the next sample.
  auto bad = command_frames(effort(999.0), 4);
  for (auto& f : bad) {
    f.data[0] ^= 0x80U;
    node.receive(f, 2000);
  }
  EXPECT_EQ(node.counters().command_bad_crc, 3U);
  EXPECT_NEAR(node.command(2000).effort_Nm_or_N[0], 100.0, 0.05) << "still the last good one";

  // The same command from a foreign source address.
  CanAddressing foreign = addr;
  foreign.ecu_source_address = 0x33;
  std::array<can::Frame, 3> ff{};
  ASSERT_EQ(can::encode_all<Set::Commands>(effort(999.0), 4, foreign, ff), can::EncodeStatus::kOk);
  for (const auto& f : ff) node.receive(f, 2000);
  EXPECT_EQ(node.counters().command_foreign_source, 3U);

  // A repeat of the good sample (counter 3 again), and a wrong DLC.
  for (const auto& f : command_frames(effort(999.0), 3)) node.receive(f, 3000);
  EXPECT_EQ(node.counters().command_repeated, 3U);
  auto short_frame = command_frames(effort(999.0), 4)[0];
  short_frame.dlc = 7;
  node.receive(short_frame, 3000);
  EXPECT_EQ(node.counters().command_bad_dlc, 1U);

  // Valid CRC but mode 3 (beyond kHold): the whole sample is dropped.
  auto oor = command_frames(effort(999.0), 4);
  for (auto& f : oor) {
    f.data[1] = static_cast<std::uint8_t>((f.data[1] & 0x0FU) | 0x30U);
    can::e2e_protect(f, can::data_id(Set::Commands::kSpec, can::parse_id(f.id).pdu_specific() - 0x20U),
                     can::alive_counter(f));
    node.receive(f, 4000);
  }
  EXPECT_EQ(node.counters().command_out_of_range, 3U);
  EXPECT_EQ(node.counters().command_samples, 1U) << "only the first good sample was taken";
  EXPECT_NEAR(node.command(4000).effort_Nm_or_N[0], 100.0, 0.05);

  // Frames whose modes disagree within one sample are not taken.
  auto a = effort(5.0), b = effort(5.0);
  b.mode = CommandMode::kDisabled;
  const auto fa = command_frames(a, 5), fb = command_frames(b, 5);
  node.receive(fa[0], 5000);
  node.receive(fb[1], 5000);
  node.receive(fa[2], 5000);
  EXPECT_EQ(node.counters().command_mode_mismatch, 1U);
  EXPECT_EQ(node.counters().command_samples, 1U);
  // And the good sample after it is taken.
  for (const auto& f : command_frames(effort(7.0), 6)) node.receive(f, 6000);
  EXPECT_EQ(node.counters().command_samples, 2U);
  EXPECT_NEAR(node.command(6000).effort_Nm_or_N[0], 7.0, 0.05);
}

TEST_F(EcuToBoom, TelemetryIsDecodedWithItsTime) {
  can::ControllerStatus cs;
  cs.mode = can::ControllerMode::kDegraded;
  cs.fault_code = 0x0102;
  cs.overrun_count = 7;
  can::Heartbeat hb;
  hb.state = can::NodeState::kOperational;
  hb.uptime_ms = 4242;
  can::WheelLoads<double> wl;
  wl.load_N = {10000, 11000, 20000, 21000};
  wl.lifted = {false, true, false, false};
  can::CgWrench<double> cw;
  cw.force_N = {10, -20, -10580};
  cw.moment_Nm = {100, 22560, -30};
  can::StabilityMeasures<double> sm;
  sm.min_load_ratio = 0.42;
  sm.cop_margin_m = 0.38;
  sm.force_angle_rad = 0.25;
  sm.critical_edge = can::TipEdge::kLeft;
  EXPECT_FALSE(node.telemetry().wheel_loads.has);
  can::Frame f;
  ASSERT_EQ(can::encode<Set::Status>(cs, 0, addr, f), can::EncodeStatus::kOk);
  node.receive(f, 100);
  ASSERT_EQ(can::encode<Set::EcuHeartbeat>(hb, 0, addr, f), can::EncodeStatus::kOk);
  node.receive(f, 200);
  ASSERT_EQ(can::encode<Set::Wheels>(wl, 0, addr, f), can::EncodeStatus::kOk);
  node.receive(f, 300);
  std::array<can::Frame, 2> w2{};
  ASSERT_EQ(can::encode_all<Set::Wrench>(cw, 0, addr, w2), can::EncodeStatus::kOk);
  node.receive(w2[0], 400);
  node.receive(w2[1], 410);
  ASSERT_EQ(can::encode<Set::Stability>(sm, 0, addr, f), can::EncodeStatus::kOk);
  node.receive(f, 500);
  can::EnvelopeStatus<double> es;
  es.reason = can::EnvelopeState::kSlowed;
  es.velocity_scale = 0.5;
  es.margin_m = 0.21;
  es.set_point_sequence = 9;
  ASSERT_EQ(can::encode<Set::Envelope>(es, 0, addr, f), can::EncodeStatus::kOk);
  node.receive(f, 550);

  const sim::EcuTelemetry& t = node.telemetry();
  ASSERT_TRUE(t.controller_status.has);
  EXPECT_EQ(t.controller_status.time_us, 100U);
  EXPECT_EQ(t.controller_status.value.mode, can::ControllerMode::kDegraded);
  EXPECT_EQ(t.controller_status.value.fault_code, 0x0102);
  EXPECT_EQ(t.controller_status.value.overrun_count, 7U);
  ASSERT_TRUE(t.ecu_heartbeat.has);
  EXPECT_EQ(t.ecu_heartbeat.value.uptime_ms, 4242U);
  ASSERT_TRUE(t.wheel_loads.has);
  EXPECT_EQ(t.wheel_loads.time_us, 300U);
  EXPECT_NEAR(t.wheel_loads.value.load_N[3], 21000.0, 25.0);
  EXPECT_TRUE(t.wheel_loads.value.lifted[1]);
  ASSERT_TRUE(t.cg_wrench.has);
  EXPECT_EQ(t.cg_wrench.time_us, 410U) << "complete with its second frame";
  EXPECT_NEAR(t.cg_wrench.value.force_N[2], -10580.0, 1.0);
  EXPECT_NEAR(t.cg_wrench.value.moment_Nm[1], 22560.0, 5.0);
  ASSERT_TRUE(t.stability.has);
  EXPECT_NEAR(t.stability.value.cop_margin_m, 0.38, 0.5e-4);
  EXPECT_EQ(t.stability.value.critical_edge, can::TipEdge::kLeft);
  ASSERT_TRUE(t.envelope_status.has);
  EXPECT_EQ(t.envelope_status.time_us, 550U);
  EXPECT_EQ(t.envelope_status.value.reason, can::EnvelopeState::kSlowed);
  EXPECT_NEAR(t.envelope_status.value.velocity_scale, 0.5, 0.0025);
  EXPECT_NEAR(t.envelope_status.value.margin_m, 0.21, 0.5e-4);
  EXPECT_EQ(t.envelope_status.value.set_point_sequence, 9U);
  EXPECT_EQ(node.counters().telemetry_frames_ok, 7U);

  // From a foreign source, or corrupt: refused, the value stays.
  CanAddressing foreign = addr;
  foreign.ecu_source_address = 0x44;
  wl.load_N[3] = 1000;
  ASSERT_EQ(can::encode<Set::Wheels>(wl, 1, foreign, f), can::EncodeStatus::kOk);
  node.receive(f, 600);
  EXPECT_EQ(node.counters().foreign_source, 1U);
  ASSERT_EQ(can::encode<Set::Wheels>(wl, 1, addr, f), can::EncodeStatus::kOk);
  f.data[3] ^= 0x10U;
  node.receive(f, 700);
  EXPECT_EQ(node.counters().telemetry_rejected, 1U);
  EXPECT_NEAR(node.telemetry().wheel_loads.value.load_N[3], 21000.0, 25.0);
  EXPECT_EQ(node.telemetry().wheel_loads.time_us, 300U);
}

TEST_F(EcuToBoom, OtherTrafficIsCountedAndDropped) {
  can::Frame std_id;
  std_id.id = 0x123;
  std_id.dlc = 8;
  node.receive(std_id, 0);
  can::Frame j1939;  // a 29-bit frame of another PGN (engine speed, EEC1)
  j1939.id = can::make_id(can::J1939Id{3, 0xF004, 0x00});
  j1939.flags = can::Frame::kExtended;
  j1939.dlc = 8;
  node.receive(j1939, 0);
  Node other;  // our own positions, looped back
  other.configure(addr, kCommandTimeout_us, 0);
  Node::TxFrames tx;
  other.publish(0, Vec5::Zero(), tx);
  for (std::size_t i = 0; i < tx.count; ++i) node.receive(tx.frames[i], 0);
  // The operator's set point is for the ECU.
  can::SetPoint<double, 5> sp;
  sp.sequence = 1;
  std::array<can::Frame, Set::SetPoint::kSpec.frames> spf{};
  ASSERT_EQ(can::encode_all<Set::SetPoint>(sp, 0, addr, spf), can::EncodeStatus::kOk);
  for (const auto& f : spf) node.receive(f, 0);
  EXPECT_EQ(node.counters().not_boomrt, 2U);
  EXPECT_EQ(node.counters().own_frames, 4U);
  EXPECT_EQ(node.counters().not_for_boom, spf.size());
  EXPECT_EQ(node.counters().frames_received, 6U + spf.size());
  EXPECT_EQ(node.counters().command_samples + node.counters().telemetry_frames_ok, 0U);
}

TEST(FaultWindows, NamesRoundTripAndBadWindowsAreRefused) {
  for (int i = 0; i < sim::kFaultKindCount; ++i) {
    const auto k = static_cast<FaultKind>(i);
    FaultKind back = FaultKind::kNone;
    ASSERT_TRUE(sim::parse_fault_kind(sim::to_string(k), back)) << sim::to_string(k);
    EXPECT_EQ(back, k);
  }
  FaultKind k = FaultKind::kBusDown;
  EXPECT_FALSE(sim::parse_fault_kind("sensor_silence", k));
  EXPECT_FALSE(sim::parse_fault_kind(nullptr, k));
  EXPECT_EQ(k, FaultKind::kBusDown);
  EXPECT_STREQ(sim::to_string(FaultKind::kCrcCorruption), "crc-corruption");

  using E = sim::FaultWindowError;
  EXPECT_EQ(sim::check_fault_window({FaultKind::kNone, 0, 10, 0, 0}, 5), E::kNoKind);
  EXPECT_EQ(sim::check_fault_window({FaultKind::kBusDown, 10, 10, 0, 0}, 5), E::kEmptyWindow);
  EXPECT_EQ(sim::check_fault_window({FaultKind::kAngleJump, 0, 10, 5, 0.1}, 5), E::kJoint);
  EXPECT_EQ(sim::check_fault_window({FaultKind::kAngleJump, 0, 10, 4, 0.0}, 5), E::kMagnitude);
  EXPECT_EQ(sim::check_fault_window({FaultKind::kCounterJump, 0, 10, 0, 14}, 5), E::kMagnitude);
  EXPECT_EQ(sim::check_fault_window({FaultKind::kCounterJump, 0, 10, 0, 1.5}, 5), E::kMagnitude);
  EXPECT_EQ(sim::check_fault_window({FaultKind::kCommandFlood, 0, 10, 0, 17}, 5), E::kMagnitude);
  EXPECT_EQ(sim::check_fault_window({FaultKind::kCommandFlood, 0, 10, 0, 16}, 5), E::kOk);
  // The tilt sensor's: a jump needs its size, the others none (and no joint).
  EXPECT_EQ(sim::check_fault_window({FaultKind::kTiltJump, 0, 10, 0, 0.0}, 5), E::kMagnitude);
  EXPECT_EQ(sim::check_fault_window({FaultKind::kTiltJump, 0, 10, 0, -0.2}, 5), E::kOk);
  EXPECT_EQ(sim::check_fault_window({FaultKind::kTiltSilence, 0, 10, 0, 0}, 5), E::kOk);
  EXPECT_EQ(sim::check_fault_window({FaultKind::kTiltNotFunctional, 0, 10, 0, 0}, 5), E::kOk);

  Node node;
  node.configure(CanAddressing{}, kCommandTimeout_us, 0);
  EXPECT_FALSE(node.add_fault({FaultKind::kAngleJump, 0, 10, -1, 0.1}));
  for (std::size_t i = 0; i < sim::kMaxFaultWindows; ++i) {
    ASSERT_TRUE(node.add_fault({FaultKind::kEcuStall, 100 * i, 100 * i + 50, 0, 0}));
  }
  EXPECT_FALSE(node.add_fault({FaultKind::kEcuStall, 5000, 6000, 0, 0})) << "full";
  EXPECT_EQ(node.counters().fault_windows_rejected, 2U);
}

TEST(BoomNodeHeap, NoAllocationOnThePerPeriodPath) {
  CanAddressing addr;
  Node node;
  node.configure(addr, kCommandTimeout_us, 0);
  ASSERT_TRUE(node.add_fault({FaultKind::kCommandFlood, 0, 1000000, 0, 4}));
  ASSERT_TRUE(node.add_fault({FaultKind::kAngleJump, 500000, 600000, 1, 0.1}));
  sim::SensorConfig<5> sc;
  sc.noise_std = {1e-4, 1e-4, 1e-4, 1e-4, 1e-4};
  sc.quantum = {1e-5, 1e-5, 1e-5, 1e-5, 1e-5};
  sc.latency_periods = 3;
  sim::JointSensors<5> sensors;
  ASSERT_TRUE(sensors.configure(sc));
  sensors.reset(pose(0));
  Node::TxFrames tx, flood;
  std::size_t allocations = 0;
  {
    test::AllocationScope scope;
    std::uint8_t counter = 0;
    for (std::uint64_t t = 0; t < 1000000; t += kPeriod_us) {
      std::array<can::Frame, 3> cmd{};
      can::JointCommands<double, 5> c;
      c.mode = CommandMode::kEffort;
      can::encode_all<Set::Commands>(c, counter, addr, cmd);
      counter = can::next_alive_counter(counter);
      for (const auto& f : cmd) node.receive(f, t);
      node.publish(t, sensors.measure(pose(t)), tx);
      node.flood_frames(t, flood);
      for (std::size_t i = 0; i < flood.count; ++i) node.receive(flood.frames[i], t);
      static_cast<void>(node.command(t));
    }
    allocations = scope.allocations();
  }
  EXPECT_EQ(allocations, 0U);
  EXPECT_EQ(node.counters().command_samples, 1000U);
  EXPECT_EQ(node.counters().command_foreign_source, 4000U);
}

}  // namespace
