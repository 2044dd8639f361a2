#include <gtest/gtest.h>

#include "boomrt/hal/message_filters.hpp"

namespace {
using boomrt::can::CanAddressing;
using boomrt::can::Frame;
using boomrt::can::Sender;
using boomrt::hal::CanFilterList;
using boomrt::hal::RxClass;
using Set = boomrt::can::MessageSet<double, 5>;

TEST(MessageFilters, EcuSubscribesExactlyTheBoomNodesFrames) {
  const CanAddressing a{};
  CanFilterList ecu;
  ASSERT_TRUE((boomrt::hal::add_filters_for_sender<double, 5>(ecu, a, Sender::kBoomSensor)));
  // BoomHeartbeat (1 frame) + JointPositions and JointEfforts (3 frames each for 5 joints).
  EXPECT_EQ(ecu.size(), 7U);

  Frame f;
  ASSERT_EQ(boomrt::can::encode<Set::BoomHeartbeat>(Set::BoomHeartbeat::Value{}, 0, a, f),
            boomrt::can::EncodeStatus::kOk);
  EXPECT_EQ(classify(ecu, f), RxClass::kAccept);
  std::array<Frame, 3> pos{};
  ASSERT_EQ(boomrt::can::encode_all<Set::Positions>(Set::Positions::Value{}, 0, a, pos),
            boomrt::can::EncodeStatus::kOk);
  for (const Frame& p : pos) EXPECT_EQ(classify(ecu, p), RxClass::kAccept) << std::hex << p.id;
  std::array<Frame, 3> efforts{};
  ASSERT_EQ(boomrt::can::encode_all<Set::Efforts>(Set::Efforts::Value{}, 0, a, efforts),
            boomrt::can::EncodeStatus::kOk);
  for (const Frame& e : efforts) EXPECT_EQ(classify(ecu, e), RxClass::kAccept) << std::hex << e.id;
  // The ECU's own messages are not for it.
  ASSERT_EQ(boomrt::can::encode<Set::Wheels>(Set::Wheels::Value{}, 0, a, f), boomrt::can::EncodeStatus::kOk);
  EXPECT_EQ(classify(ecu, f), RxClass::kForeign);
  Frame short_frame = pos[0];
  short_frame.dlc = 7;
  EXPECT_EQ(classify(ecu, short_frame), RxClass::kWrongDlc);
}

TEST(MessageFilters, FollowTheConfiguredSourceAddresses) {
  CanAddressing moved{};
  moved.boom_sensor_source_address = 0x91;
  CanFilterList ecu;
  ASSERT_TRUE((boomrt::hal::add_filters_for_sender<double, 5>(ecu, moved, Sender::kBoomSensor)));
  Frame f;
  ASSERT_EQ(boomrt::can::encode<Set::BoomHeartbeat>(Set::BoomHeartbeat::Value{}, 0, CanAddressing{}, f),
            boomrt::can::EncodeStatus::kOk);
  EXPECT_EQ(classify(ecu, f), RxClass::kForeign);  // the old address is someone else now
  ASSERT_EQ(boomrt::can::encode<Set::BoomHeartbeat>(Set::BoomHeartbeat::Value{}, 0, moved, f),
            boomrt::can::EncodeStatus::kOk);
  EXPECT_EQ(classify(ecu, f), RxClass::kAccept);
}

TEST(MessageFilters, SensorSideSeesEveryEcuMessage) {
  CanFilterList boom;
  ASSERT_TRUE((boomrt::hal::add_filters_for_sender<double, 5>(boom, CanAddressing{}, Sender::kEcu)));
  // EcuHeartbeat, ControllerStatus, JointCommands (3), WheelLoads, CgWrench (2), Stability,
  // EnvelopeStatus, PayloadEstimate, TipStatus (2).
  EXPECT_EQ(boom.size(), 13U);
}

// The operator console's side (the same list the boom node and telemetry install):
// the ECU's TipStatus passes, the console's own TipSetPoint does not.
TEST(MessageFilters, OperatorSideSeesTheTipStatusAndNotItsOwnTipSetPoint) {
  CanFilterList console;
  ASSERT_TRUE((boomrt::hal::add_filters_for_sender<double, 5>(console, CanAddressing{}, Sender::kEcu)));
  Set::TipStatus::Value ts{};
  ts.state = boomrt::can::TipState::kMoving;
  std::array<Frame, Set::TipStatus::kSpec.frames> status{};
  ASSERT_EQ(boomrt::can::encode_all<Set::TipStatus>(ts, 0, CanAddressing{}, status), boomrt::can::EncodeStatus::kOk);
  for (const Frame& f : status) EXPECT_EQ(classify(console, f), RxClass::kAccept) << std::hex << f.id;
  std::array<Frame, Set::TipSetPoint::kSpec.frames> request{};
  ASSERT_EQ(boomrt::can::encode_all<Set::TipSetPoint>(Set::TipSetPoint::Value{}, 0, CanAddressing{}, request),
            boomrt::can::EncodeStatus::kOk);
  for (const Frame& f : request) EXPECT_EQ(classify(console, f), RxClass::kForeign) << std::hex << f.id;
}

TEST(MessageFilters, EcuSeesTheOperatorsSetPoints) {
  CanFilterList ecu;
  ASSERT_TRUE((boomrt::hal::add_filters_for_sender<double, 5>(ecu, CanAddressing{}, Sender::kOperator)));
  EXPECT_EQ(ecu.size(), 7U);  // SetPoint: a header frame and three joint frames; TipSetPoint: 3
  Set::SetPoint::Value sp{};
  sp.sequence = 7;
  std::array<boomrt::can::Frame, Set::SetPoint::kSpec.frames> frames{};
  ASSERT_EQ(boomrt::can::encode_all<Set::SetPoint>(sp, 0, CanAddressing{}, frames), boomrt::can::EncodeStatus::kOk);
  for (const auto& f : frames) EXPECT_EQ(classify(ecu, f), RxClass::kAccept);
  Set::TipSetPoint::Value tip{};
  tip.tip_truck_m = {-2.5, 3.0, 7.25};
  std::array<boomrt::can::Frame, Set::TipSetPoint::kSpec.frames> tip_frames{};
  ASSERT_EQ(boomrt::can::encode_all<Set::TipSetPoint>(tip, 0, CanAddressing{}, tip_frames),
            boomrt::can::EncodeStatus::kOk);
  for (const auto& f : tip_frames) EXPECT_EQ(classify(ecu, f), RxClass::kAccept);
}

TEST(MessageFilters, ReportsWhenTheListIsFull) {
  CanFilterList almost_full;
  for (std::size_t i = 0; i + 2 < CanFilterList::kMaxFilters; ++i) {
    ASSERT_TRUE(almost_full.add_exact(static_cast<std::uint32_t>(0x100 + i), false, 8));
  }
  EXPECT_FALSE((boomrt::hal::add_filters_for_sender<double, 5>(almost_full, CanAddressing{}, Sender::kEcu)));
  EXPECT_EQ(almost_full.size(), CanFilterList::kMaxFilters);
}

namespace boomrt_ecu_rx {
using boomrt::hal::EcuReceiveConfig;

template <class M>
std::array<Frame, M::kSpec.frames> frames_of(const CanAddressing& a) {
  std::array<Frame, M::kSpec.frames> f{};
  EXPECT_EQ(boomrt::can::encode_all<M>(typename M::Value{}, 0, a, f), boomrt::can::EncodeStatus::kOk);
  return f;
}

// Every frame of M: accepted with its own length (when `received`), refused at any
// other length; foreign when the ECU does not receive M.
template <class M>
void expect_message(const CanFilterList& l, const CanAddressing& a, bool received) {
  for (const Frame& f : frames_of<M>(a)) {
    EXPECT_EQ(classify(l, f), received ? RxClass::kAccept : RxClass::kForeign) << M::kSpec.name << std::hex << " " << f.id;
    for (std::uint8_t dlc = 0; dlc <= 8; ++dlc) {
      if (dlc == f.dlc) continue;
      Frame other = f;
      other.dlc = dlc;
      EXPECT_EQ(classify(l, other), received ? RxClass::kWrongDlc : RxClass::kForeign)
          << M::kSpec.name << " dlc " << static_cast<int>(dlc);
    }
  }
}

TEST(EcuReceiveFilters, EveryMessageTheEcuReceivesPassesAtItsExactLengthAndNoOtherMessageDoes) {
  EcuReceiveConfig c;
  c.addressing.boom_sensor_source_address = 0x91;
  c.addressing.operator_source_address = 0x92;
  CanFilterList l;
  l.add_exact(0x123, false, 8);  // a stale entry: the function starts from an empty list
  ASSERT_TRUE((boomrt::hal::ecu_receive_filters<double, 5>(c, l)));
  // BoomHeartbeat 1 + JointPositions 3 + JointEfforts 3 (boom) + SetPoint 4 + TipSetPoint 3
  // (operator).
  EXPECT_EQ(l.size(), 14U);
  const CanAddressing& a = c.addressing;
  expect_message<Set::BoomHeartbeat>(l, a, true);
  expect_message<Set::Positions>(l, a, true);
  expect_message<Set::Efforts>(l, a, true);
  expect_message<Set::SetPoint>(l, a, true);
  expect_message<Set::TipSetPoint>(l, a, true);
  expect_message<Set::TipStatus>(l, a, false);
  expect_message<Set::Payload>(l, a, false);
  expect_message<Set::EcuHeartbeat>(l, a, false);
  expect_message<Set::Status>(l, a, false);
  expect_message<Set::Commands>(l, a, false);
  expect_message<Set::Wheels>(l, a, false);
  expect_message<Set::Wrench>(l, a, false);
  expect_message<Set::Stability>(l, a, false);
  expect_message<Set::Envelope>(l, a, false);
  // The boom's frames from the default address are someone else's now.
  for (const Frame& f : frames_of<Set::Positions>(CanAddressing{})) EXPECT_EQ(classify(l, f), RxClass::kForeign);
  // Standard 11-bit frames never match the 29-bit list.
  Frame std_frame = frames_of<Set::Positions>(a)[0];
  std_frame.flags = 0;
  std_frame.id &= 0x7FFU;
  EXPECT_EQ(classify(l, std_frame), RxClass::kForeign);
}

TEST(EcuReceiveFilters, AJ1939MessageMatchesItsPgnAndSourceAtAnyPriorityWithItsExactLength) {
  CanFilterList l;
  constexpr std::uint32_t kPgn = 0xF029;  // SSI2
  ASSERT_TRUE(boomrt::hal::add_j1939_filter(l, kPgn, 0xE2, 8));
  Frame f;
  f.flags = Frame::kExtended;
  f.dlc = 8;
  for (std::uint8_t prio = 0; prio < 8; ++prio) {
    f.id = boomrt::can::make_id(boomrt::can::J1939Id{prio, kPgn, 0xE2});
    EXPECT_EQ(classify(l, f), RxClass::kAccept) << "priority " << static_cast<int>(prio);
  }
  f.id = boomrt::can::make_id(boomrt::can::J1939Id{3, kPgn, 0xE3});
  EXPECT_EQ(classify(l, f), RxClass::kForeign) << "another source address";
  f.id = boomrt::can::make_id(boomrt::can::J1939Id{3, 0xF02A, 0xE2});
  EXPECT_EQ(classify(l, f), RxClass::kForeign) << "another PGN";
  f.id = boomrt::can::make_id(boomrt::can::J1939Id{3, kPgn, 0xE2});
  f.dlc = 6;
  EXPECT_EQ(classify(l, f), RxClass::kWrongDlc);
  EXPECT_FALSE(boomrt::hal::add_j1939_filter(l, 0x40000, 0xE2, 8)) << "a PGN is 18 bits";
  EXPECT_FALSE(boomrt::hal::add_j1939_filter(l, kPgn, 0xE2, 9)) << "a classic CAN frame has at most 8 bytes";
  EXPECT_EQ(l.size(), 1U);
}

}  // namespace boomrt_ecu_rx
// The chassis tilt sensor's SSI2: its PGN from its source address at any priority,
// any length (the receiver judges that), and nothing else.
TEST(MessageFilters, TheTiltSensorsSsi2PassesAtAnyPriorityFromItsAddressOnly) {
  CanFilterList ecu;
  ASSERT_TRUE(boomrt::hal::add_tilt_sensor_filter(ecu, 0xE2));
  boomrt::can::SlopeSensor2 v;
  v.roll_rad = 0.05;
  Frame f;
  for (std::uint8_t prio = 0; prio <= 7; ++prio) {
    ASSERT_EQ(boomrt::can::encode_ssi2(v, 0xE2, prio, f), boomrt::can::EncodeStatus::kOk);
    EXPECT_EQ(classify(ecu, f), RxClass::kAccept) << "priority " << int(prio);
  }
  Frame short_frame = f;
  short_frame.dlc = 6;
  EXPECT_EQ(classify(ecu, short_frame), RxClass::kAccept) << "the receiver counts a wrong length";
  ASSERT_EQ(boomrt::can::encode_ssi2(v, 0xE3, 3, f), boomrt::can::EncodeStatus::kOk);
  EXPECT_EQ(classify(ecu, f), RxClass::kForeign) << "another sender";
  Frame other_pgn = f;
  other_pgn.id = boomrt::can::make_id(boomrt::can::J1939Id{3, 0xF02A, 0xE2});  // SSI (PGN 61482)
  EXPECT_EQ(classify(ecu, other_pgn), RxClass::kForeign);
  // With the boom's and the operator's messages the list stays well within its room.
  ASSERT_TRUE((boomrt::hal::add_filters_for_sender<double, 5>(ecu, CanAddressing{}, Sender::kBoomSensor)));
  ASSERT_TRUE((boomrt::hal::add_filters_for_sender<double, 5>(ecu, CanAddressing{}, Sender::kOperator)));
  EXPECT_EQ(ecu.size(), 15U);
}
}  // namespace
