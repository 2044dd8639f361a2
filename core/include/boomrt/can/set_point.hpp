#pragma once
// Set point, operator -> ECU: where the joints should go and in what time, and
// the operator's reset request. 1 + (N+1)/2 frames, one alive counter per sample:
//   frame 0 (GE 0x40)      byte 1 bit 4 reset request; bytes 2-3 move time, 16-bit
//                          unsigned, 1 ms per bit, 0..65.535 s; byte 4 sequence
//                          (uint8, the operator bumps it for every new set point)
//   frame k >= 1 (0x40+k)  joints 2(k-1) and 2(k-1)+1: 24-bit signed, 1e-6 rad
//                          or 1e-6 m per bit, -8.388608..8.388607 (as JointPositions)
// The operator sends it periodically (10 Hz); a sample whose sequence differs from
// the previous one starts a move, a repeat changes nothing.
#include <array>
#include <cstdint>

#include "boomrt/can/joint_pairs.hpp"
#include "boomrt/can/message_codec.hpp"

namespace boomrt::can {

template <typename S, int N>
struct SetPoint {
  std::array<S, N> position_rad_or_m{};  // target of joint i in rad (revolute) or m (prismatic)
  S move_time_s = 0;                     // time to get there (0: as fast as the limits allow)
  std::uint8_t sequence = 0;             // a new value starts a move
  bool reset_request = false;            // clear a latched FAULT (needs fresh joint data)
};

template <typename S, int N>
struct SetPointMessage {
  static_assert(N >= 1 && 1 + (N + 1) / 2 <= static_cast<int>(kMaxFramesPerMessage), "joint count");
  using Value = SetPoint<S, N>;
  static constexpr unsigned kJointsPerFrame = 2;
  static constexpr MessageSpec kSpec{"SetPoint", ge::kSetPoint, 3, Sender::kOperator,
                                     static_cast<std::uint8_t>(1 + (N + 1) / 2)};
  static constexpr SignalSpec kResetRequest{12, 1, false, 1.0, 0.0, 0.0, 1.0};
  static constexpr SignalSpec kMoveTime{16, 16, false, 1e-3, 0.0, 0.0, 65.535};
  static constexpr SignalSpec kSequence{32, 8, false, 1.0, 0.0, 0.0, 255.0};
  static constexpr SignalSpec kPosition[kJointsPerFrame] = {
      {16, 24, true, 1e-6, 0.0, -8.388608, 8.388607},
      {40, 24, true, 1e-6, 0.0, -8.388608, 8.388607},
  };

  static EncodeStatus pack(const Value& v, unsigned k, Payload& d) {
    if (k == 0) {
      put_raw(d, kResetRequest, v.reset_request ? 1 : 0);
      put_raw(d, kSequence, v.sequence);
      return put_physical(d, kMoveTime, v.move_time_s);
    }
    return put_joint_pair(d, k - 1, kPosition, v.position_rad_or_m);
  }

  static void unpack(const Payload& d, unsigned k, Value& v, bool& out_of_range) {
    if (k == 0) {
      v.reset_request = get_raw(d, kResetRequest) != 0;
      v.sequence = static_cast<std::uint8_t>(get_raw(d, kSequence));
      v.move_time_s = get_physical<S>(d, kMoveTime, out_of_range);
      return;
    }
    get_joint_pair(d, k - 1, kPosition, v.position_rad_or_m, out_of_range);
  }
};

}  // namespace boomrt::can
