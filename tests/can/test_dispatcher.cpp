// The receive dispatcher: routing by id, multi-frame sample assembly, foreign and
// unknown traffic, per-message timeouts, and no heap over 100,000 decodes.
#include <gtest/gtest.h>

#include <cmath>

#include "alloc_counter.hpp"
#include "boomrt/can/rx_dispatcher.hpp"

namespace {

using namespace boomrt::can;
using Set = MessageSet<double, 5>;

JointPositions<double, 5> positions(double base) {
  JointPositions<double, 5> p;
  for (std::size_t j = 0; j < 5; ++j) p.position_rad_or_m[j] = base + 0.1 * static_cast<double>(j);
  return p;
}

class Dispatcher : public ::testing::Test {
 protected:
  void SetUp() override { rx.configure(CanAddressing{}, RxConfig{}, 0); }
  RxDispatcher<double, 5> rx;
};

TEST_F(Dispatcher, RoutesEveryMessageAndDeliversItsValue) {
  std::uint64_t t = 100;
  std::array<Frame, 3> jp;
  ASSERT_EQ(encode_all<Set::Positions>(positions(1.0), 4, CanAddressing{}, jp), EncodeStatus::kOk);
  for (unsigned k = 0; k < 3; ++k) {
    const DispatchResult r = rx.dispatch(jp[k], t++);
    EXPECT_EQ(r.kind, MessageKind::kJointPositions);
    EXPECT_EQ(r.frame_index, k);
    EXPECT_EQ(r.decode, DecodeStatus::kOk);
    EXPECT_EQ(r.e2e, E2EStatus::kOk);
    EXPECT_EQ(r.sample_complete, k == 2) << "complete with its last frame";
  }
  for (std::size_t j = 0; j < 5; ++j) {
    EXPECT_NEAR(rx.joint_positions().value().position_rad_or_m[j], 1.0 + 0.1 * static_cast<double>(j), 1e-6);
  }
  EXPECT_EQ(rx.joint_positions().value_time_us(), 102U);

  JointCommands<double, 5> cmd;
  cmd.mode = CommandMode::kEffort;
  cmd.effort_Nm_or_N = {100, 200, 300, 400, 500};
  std::array<Frame, 3> jc;
  ASSERT_EQ(encode_all<Set::Commands>(cmd, 0, CanAddressing{}, jc), EncodeStatus::kOk);
  for (const Frame& f : jc) EXPECT_EQ(rx.dispatch(f, t++).kind, MessageKind::kJointCommands);
  EXPECT_EQ(rx.joint_commands().value().mode, CommandMode::kEffort);
  EXPECT_NEAR(rx.joint_commands().value().effort_Nm_or_N[4], 500.0, 0.05);

  Frame f;
  WheelLoads<double> w;
  w.load_N = {1000, 2000, 3000, 4000};
  ASSERT_EQ(encode<Set::Wheels>(w, 0, CanAddressing{}, f), EncodeStatus::kOk);
  EXPECT_EQ(rx.dispatch(f, t++).kind, MessageKind::kWheelLoads);
  EXPECT_NEAR(rx.wheel_loads().value().load_N[3], 4000.0, 1e-9);

  CgWrench<double> cw;
  cw.force_N = {10, 20, -9806};
  cw.moment_Nm = {100, 98066, 0};
  std::array<Frame, 2> wf;
  ASSERT_EQ(encode_all<Set::Wrench>(cw, 0, CanAddressing{}, wf), EncodeStatus::kOk);
  for (const Frame& x : wf) EXPECT_EQ(rx.dispatch(x, t++).kind, MessageKind::kCgWrench);
  EXPECT_NEAR(rx.cg_wrench().value().moment_Nm[1], 98070.0, 1e-9);  // 10 N m steps

  StabilityMeasures<double> s{0.42, 0.31, 0.2, TipEdge::kLeft, false};
  ASSERT_EQ(encode<Set::Stability>(s, 0, CanAddressing{}, f), EncodeStatus::kOk);
  EXPECT_EQ(rx.dispatch(f, t++).kind, MessageKind::kStability);
  EXPECT_EQ(rx.stability().value().critical_edge, TipEdge::kLeft);

  ASSERT_EQ(encode<Set::Status>(ControllerStatus{ControllerMode::kDegraded, 7, 3}, 0, CanAddressing{}, f),
            EncodeStatus::kOk);
  EXPECT_EQ(rx.dispatch(f, t++).kind, MessageKind::kControllerStatus);
  EXPECT_EQ(rx.controller_status().value().fault_code, 7);

  ASSERT_EQ(encode<Set::EcuHeartbeat>(Heartbeat{NodeState::kOperational, 55, 1}, 0, CanAddressing{}, f),
            EncodeStatus::kOk);
  EXPECT_EQ(rx.dispatch(f, t++).kind, MessageKind::kEcuHeartbeat);
  ASSERT_EQ(encode<Set::BoomHeartbeat>(Heartbeat{NodeState::kDegraded, 66, 1}, 0, CanAddressing{}, f),
            EncodeStatus::kOk);
  EXPECT_EQ(rx.dispatch(f, t++).kind, MessageKind::kBoomHeartbeat);
  EXPECT_EQ(rx.ecu_heartbeat().value().uptime_ms, 55U);
  EXPECT_EQ(rx.boom_heartbeat().value().state, NodeState::kDegraded);

  EXPECT_EQ(rx.counters().frames, 13U);  // 3 + 3 + 1 + 2 + 1 + 1 + 1 + 1
  EXPECT_EQ(rx.counters().routed, 13U);
  EXPECT_EQ(rx.codec_counters().decoded, 13U);
}

TEST_F(Dispatcher, SetPointFromTheOperatorArrivesWholeAndEnvelopeStatusIsRouted) {
  SetPoint<double, 5> sp;
  sp.position_rad_or_m = {1.25, 0.5, -0.125, 2.75, -1.5};
  sp.move_time_s = 4.321;
  sp.sequence = 201;
  sp.reset_request = true;
  std::array<Frame, Set::SetPoint::kSpec.frames> f{};
  static_assert(Set::SetPoint::kSpec.frames == 4, "header + 3 frames of two joints for N = 5");
  ASSERT_EQ(encode_all<Set::SetPoint>(sp, 7, CanAddressing{}, f), EncodeStatus::kOk);
  for (unsigned k = 0; k < f.size(); ++k) {
    const J1939Id id = parse_id(f[k].id);
    EXPECT_EQ(id.source_address, 0x82) << "the operator's default address";
    EXPECT_EQ(id.pdu_specific(), 0x40 + k);
    EXPECT_EQ(id.priority, 3);
    const DispatchResult r = rx.dispatch(f[k], 10 + k);
    EXPECT_EQ(r.kind, MessageKind::kSetPoint);
    EXPECT_EQ(r.e2e, E2EStatus::kOk);
    EXPECT_EQ(r.sample_complete, k + 1 == f.size());
  }
  const SetPoint<double, 5>& got = rx.set_point().value();
  for (std::size_t j = 0; j < 5; ++j) EXPECT_DOUBLE_EQ(got.position_rad_or_m[j], sp.position_rad_or_m[j]);
  EXPECT_NEAR(got.move_time_s, 4.321, 1e-12);
  EXPECT_EQ(got.sequence, 201);
  EXPECT_TRUE(got.reset_request);
  EXPECT_EQ(rx.set_point().poll(20), E2EStatus::kOk);
  // A set point from the ECU's address is not the operator's: foreign source.
  Frame spoof = f[0];
  spoof.id = make_id(3, 0x40, CanAddressing{}.ecu_source_address);
  EXPECT_EQ(rx.dispatch(spoof, 21).kind, MessageKind::kNone);
  EXPECT_EQ(rx.counters().foreign_source, 1U);
  // A group extension beyond the set point's frames is unknown.
  Frame beyond = f[0];
  beyond.id = make_id(3, 0x44, CanAddressing{}.operator_source_address);
  EXPECT_EQ(rx.dispatch(beyond, 22).kind, MessageKind::kNone);
  EXPECT_EQ(rx.counters().unknown_group, 1U);

  EnvelopeStatus<double> es;
  es.reason = EnvelopeState::kSlowed;
  es.set_point_refused = false;
  es.set_point_sequence = 201;
  es.velocity_scale = 0.35;
  es.margin_m = 0.2345;
  es.margin_predicted_m = 0.1987;
  Frame ef;
  ASSERT_EQ(encode<Set::Envelope>(es, 0, CanAddressing{}, ef), EncodeStatus::kOk);
  EXPECT_EQ(rx.dispatch(ef, 23).kind, MessageKind::kEnvelopeStatus);
  EXPECT_EQ(rx.envelope_status().value().reason, EnvelopeState::kSlowed);
  EXPECT_EQ(rx.envelope_status().value().set_point_sequence, 201);
  EXPECT_NEAR(rx.envelope_status().value().velocity_scale, 0.35, 0.0025);
  EXPECT_NEAR(rx.envelope_status().value().margin_m, 0.2345, 0.5e-4);
  EXPECT_NEAR(rx.envelope_status().value().margin_predicted_m, 0.1987, 0.5e-4);
}

TEST_F(Dispatcher, FramesOfDifferentSamplesAreNeverMixed) {
  std::array<Frame, 3> a;
  std::array<Frame, 3> b;
  ASSERT_EQ(encode_all<Set::Positions>(positions(1.0), 3, CanAddressing{}, a), EncodeStatus::kOk);
  ASSERT_EQ(encode_all<Set::Positions>(positions(2.0), 4, CanAddressing{}, b), EncodeStatus::kOk);
  // Sample 3 loses its last frame; sample 4's frames arrive out of order.
  EXPECT_FALSE(rx.dispatch(a[0], 10).sample_complete);
  EXPECT_FALSE(rx.dispatch(a[1], 11).sample_complete);
  EXPECT_FALSE(rx.dispatch(b[2], 20).sample_complete);
  EXPECT_FALSE(rx.joint_positions().has_value());
  EXPECT_EQ(rx.joint_positions().assembler().counters().incomplete, 1U);
  EXPECT_FALSE(rx.dispatch(b[1], 21).sample_complete);
  const DispatchResult r = rx.dispatch(b[0], 22);
  EXPECT_TRUE(r.sample_complete);
  ASSERT_TRUE(rx.joint_positions().has_value());
  for (std::size_t j = 0; j < 5; ++j) {
    EXPECT_NEAR(rx.joint_positions().value().position_rad_or_m[j], 2.0 + 0.1 * static_cast<double>(j), 1e-6)
        << "every joint from sample 4";
  }
  EXPECT_EQ(rx.joint_positions().assembler().counters().complete, 1U);
  // A repeated frame is not data: it cannot complete or disturb a sample.
  const DispatchResult rep = rx.dispatch(b[0], 23);
  EXPECT_EQ(rep.e2e, E2EStatus::kRepeated);
  EXPECT_FALSE(rep.sample_complete);
}

TEST_F(Dispatcher, ForeignAndUnknownTrafficIsCountedAndNotRouted) {
  Frame std11;
  std11.id = 0x123;
  std11.dlc = 8;
  EXPECT_EQ(rx.dispatch(std11, 1).kind, MessageKind::kNone);
  Frame ccvs;  // J1939 CCVS from the engine: PGN 0xFEF1, SA 0x00
  ccvs.id = 0x18FEF100;
  ccvs.flags = Frame::kExtended;
  ccvs.dlc = 8;
  EXPECT_EQ(rx.dispatch(ccvs, 2).kind, MessageKind::kNone);
  Frame spoof;  // boomrt's joint-position group extension from another node
  ASSERT_EQ(encode<Set::Positions>(positions(0.0), 0, 0, CanAddressing{0x10, 0x11}, spoof), EncodeStatus::kOk);
  EXPECT_EQ(rx.dispatch(spoof, 3).kind, MessageKind::kNone);
  Frame unknown;  // proprietary B from the ECU's address, unused group extension
  unknown.id = make_id(6, 0x77, 0x80);
  unknown.flags = Frame::kExtended;
  unknown.dlc = 8;
  EXPECT_EQ(rx.dispatch(unknown, 4).kind, MessageKind::kNone);
  Frame beyond = unknown;  // group extension 0x13: a 4th position frame, which N = 5 lacks
  beyond.id = make_id(2, 0x13, 0x81);
  EXPECT_EQ(rx.dispatch(beyond, 5).kind, MessageKind::kNone);
  Frame rtr;
  rtr.id = make_id(2, 0x10, 0x81);
  rtr.flags = Frame::kExtended | Frame::kRemote;
  EXPECT_EQ(rx.dispatch(rtr, 6).kind, MessageKind::kNone);
  Frame err;
  err.flags = Frame::kError;
  err.id = 0x40;  // bus-off
  EXPECT_EQ(rx.dispatch(err, 7).kind, MessageKind::kNone);
  const DispatchCounters& c = rx.counters();
  EXPECT_EQ(c.frames, 7U);
  EXPECT_EQ(c.routed, 0U);
  EXPECT_EQ(c.standard_id, 1U);
  EXPECT_EQ(c.foreign_pgn, 1U);
  EXPECT_EQ(c.foreign_source, 1U);
  EXPECT_EQ(c.unknown_group, 2U);
  EXPECT_EQ(c.remote, 1U);
  EXPECT_EQ(c.error_frames, 1U);
  EXPECT_EQ(rx.joint_positions().receiver(0).counters().ok, 0U) << "no receiver saw foreign traffic";
}

TEST_F(Dispatcher, WrongPriorityAndCorruptFramesReachTheReceiverAsBadCrc) {
  Frame f;
  ASSERT_EQ(encode<Set::Stability>(StabilityMeasures<double>{}, 0, CanAddressing{}, f), EncodeStatus::kOk);
  Frame prio = f;
  prio.id = make_id(7, 0x33, 0x80);
  DispatchResult r = rx.dispatch(prio, 1);
  EXPECT_EQ(r.kind, MessageKind::kStability);
  EXPECT_EQ(r.decode, DecodeStatus::kWrongId);
  EXPECT_EQ(r.e2e, E2EStatus::kBadCrc);
  Frame bad = f;
  bad.data[6] ^= 0x01;
  r = rx.dispatch(bad, 2);
  EXPECT_EQ(r.decode, DecodeStatus::kBadCrc);
  EXPECT_EQ(r.e2e, E2EStatus::kBadCrc);
  EXPECT_FALSE(rx.stability().has_value());
  const E2ECounters& c = rx.stability().receiver(0).counters();
  EXPECT_EQ(c.wrong_id, 1U);
  EXPECT_EQ(c.crc_mismatch, 1U);
  EXPECT_EQ(rx.codec_counters().decode_wrong_id, 1U);
  EXPECT_EQ(rx.codec_counters().decode_bad_crc, 1U);
}

TEST_F(Dispatcher, PollReportsNewSamplesNoNewDataAndTimeouts) {
  // RxConfig{}: joint positions time out after 10 ms.
  std::array<Frame, 3> jp;
  ASSERT_EQ(encode_all<Set::Positions>(positions(0.5), 0, CanAddressing{}, jp), EncodeStatus::kOk);
  for (const Frame& f : jp) rx.dispatch(f, 1000);
  EXPECT_EQ(rx.joint_positions().poll(1000), E2EStatus::kOk);
  EXPECT_EQ(rx.joint_positions().poll(2000), E2EStatus::kNoNewData);
  EXPECT_EQ(rx.joint_positions().poll(10999), E2EStatus::kNoNewData);
  EXPECT_EQ(rx.joint_positions().poll(11000), E2EStatus::kTimeout);
  // One frame of the set keeps arriving, the others do not: still a timeout.
  std::array<Frame, 3> next;
  ASSERT_EQ(encode_all<Set::Positions>(positions(0.5), 1, CanAddressing{}, next), EncodeStatus::kOk);
  rx.dispatch(next[0], 11500);
  EXPECT_EQ(rx.joint_positions().poll(11500), E2EStatus::kTimeout);
  rx.dispatch(next[1], 11600);
  rx.dispatch(next[2], 11700);
  EXPECT_EQ(rx.joint_positions().poll(11800), E2EStatus::kOk);
  // Heartbeats: 300 ms; never received at all -> timeout counted from configure().
  EXPECT_EQ(rx.boom_heartbeat().poll(299999), E2EStatus::kNoNewData);
  EXPECT_EQ(rx.boom_heartbeat().poll(300000), E2EStatus::kTimeout);
}

TEST_F(Dispatcher, HundredThousandDecodesAllocateNothing) {
  // Every frame encoded up front; the loop re-protects with a running counter.
  std::array<Frame, 3> jp;
  std::array<Frame, 3> jc;
  ASSERT_EQ(encode_all<Set::Positions>(positions(0.1), 0, CanAddressing{}, jp), EncodeStatus::kOk);
  JointCommands<double, 5> cmd;
  cmd.mode = CommandMode::kEffort;
  ASSERT_EQ(encode_all<Set::Commands>(cmd, 0, CanAddressing{}, jc), EncodeStatus::kOk);
  std::uint32_t completes = 0;
  std::size_t allocations = 0;
  {
    boomrt::test::AllocationScope scope;
    std::uint8_t counter = 0;
    std::uint64_t now_us = 1000;
    auto p = positions(0.1);
    for (int i = 0; i < 100000 / 6; ++i) {
      counter = next_alive_counter(counter);
      now_us += 1000;
      p.position_rad_or_m[0] = 1e-6 * static_cast<double>(i % 1000);
      encode_all<Set::Positions>(p, counter, CanAddressing{}, jp);
      encode_all<Set::Commands>(cmd, counter, CanAddressing{}, jc);
      for (const Frame& f : jp) completes += rx.dispatch(f, now_us).sample_complete ? 1U : 0U;
      for (const Frame& f : jc) completes += rx.dispatch(f, now_us).sample_complete ? 1U : 0U;
      rx.joint_positions().poll(now_us);
      rx.joint_commands().poll(now_us);
    }
    allocations = scope.allocations();
  }
  EXPECT_EQ(allocations, 0U);
  EXPECT_EQ(completes, 2U * (100000 / 6));
  EXPECT_EQ(rx.counters().routed, 6U * (100000 / 6));
  EXPECT_EQ(rx.joint_positions().receiver(2).counters().ok, 100000U / 6);
  EXPECT_NEAR(rx.joint_positions().value().position_rad_or_m[0], 1e-6 * ((100000 / 6 - 1) % 1000), 1e-9);
}

}  // namespace

namespace {

TEST(MessageTx, CountersAdvancePerSampleAndNotOnRefusal) {
  using namespace boomrt::can;
  MessageTx<Set::Positions> tx;
  RxDispatcher<double, 5> rx;
  rx.configure(CanAddressing{}, RxConfig{}, 0);
  std::array<Frame, 3> frames;
  auto p = positions(0.2);
  std::uint64_t now_us = 0;
  for (int i = 0; i < 40; ++i) {
    if (i == 20) {
      auto bad = p;
      bad.position_rad_or_m[1] = std::nan("");
      EXPECT_EQ(tx.encode(bad, CanAddressing{}, frames), EncodeStatus::kRefusedNaN);
    }
    ASSERT_EQ(tx.encode(p, CanAddressing{}, frames), EncodeStatus::kOk);
    for (const Frame& f : frames) {
      EXPECT_EQ(alive_counter(f), i % 15);
      const DispatchResult r = rx.dispatch(f, now_us += 100);
      EXPECT_EQ(r.e2e, E2EStatus::kOk) << i;
    }
  }
  EXPECT_EQ(tx.counters().encoded, 40U);
  EXPECT_EQ(tx.counters().encode_refused_nan, 1U);
  EXPECT_EQ(rx.joint_positions().receiver(0).counters().ok_some_lost, 0U) << "a refusal is not a gap";
  EXPECT_EQ(rx.joint_positions().assembler().counters().complete, 40U);
}

}  // namespace
