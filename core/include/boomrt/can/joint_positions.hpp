#pragma once
// Joint positions, boom sensors -> ECU. Two joints per frame, frame k carries
// joints 2k and 2k+1 (group extension 0x10 + k); every frame of one sample has the
// same alive counter. Position: 24-bit signed, 1e-6 rad (revolute) or 1e-6 m
// (prismatic) per bit, range -8.388608 .. 8.388607: the turntable's -0.3..6.5 rad
// with room, 1e-6 rad resolution (the brief asks for 1e-5).
#include <array>
#include <cstdint>

#include "boomrt/can/joint_pairs.hpp"
#include "boomrt/can/message_codec.hpp"

namespace boomrt::can {

template <typename S, int N>
struct JointPositions {
  std::array<S, N> position_rad_or_m{};  // joint i in rad (revolute) or m (prismatic)
};

template <typename S, int N>
struct JointPositionsMessage {
  static_assert(N >= 1 && N <= 2 * static_cast<int>(kMaxFramesPerMessage), "joint count");
  using Value = JointPositions<S, N>;
  static constexpr unsigned kJointsPerFrame = 2;
  static constexpr MessageSpec kSpec{"JointPositions", ge::kJointPositions, 2, Sender::kBoomSensor,
                                     static_cast<std::uint8_t>((N + 1) / 2)};
  static constexpr SignalSpec kPosition[kJointsPerFrame] = {
      {16, 24, true, 1e-6, 0.0, -8.388608, 8.388607},
      {40, 24, true, 1e-6, 0.0, -8.388608, 8.388607},
  };

  static EncodeStatus pack(const Value& v, unsigned k, Payload& d) {
    return put_joint_pair(d, k, kPosition, v.position_rad_or_m);
  }

  static void unpack(const Payload& d, unsigned k, Value& v, bool& out_of_range) {
    get_joint_pair(d, k, kPosition, v.position_rad_or_m, out_of_range);
  }
};

}  // namespace boomrt::can
