#pragma once
// Measured joint efforts, boom sensors -> ECU: what the cylinder pressure
// transducers and the turntable drive's port pressures give, turned into joint
// torque [N m] (revolute) or force [N] (prismatic). Two joints per frame, frame k
// carries joints 2k and 2k+1 (group extension 0x50 + k); every frame of one sample
// has the same alive counter. 100 Hz, priority 3.
//
// Effort: 24-bit signed, 0.1 N m (or N) per bit, range +-800 kN m, the scale of
// JointCommands, so a logger compares commanded and measured efforts raw for raw.
// The range is 4x the default boom's effort limit (2e5 N m) and covers a holding
// reaction or a relief-valve spike above the rated effort; 0.1 N m is far below a
// pressure transducer's own error (0.25 % of full scale: hundreds of N m here), so
// the wire adds nothing measurable to the sensor's error.
#include <array>
#include <cstdint>

#include "boomrt/can/joint_pairs.hpp"
#include "boomrt/can/message_codec.hpp"

namespace boomrt::can {

// The boom sends its measured efforts every 10 ms (100 Hz).
constexpr std::uint64_t kJointEffortsPeriod_us = 10000;

template <typename S, int N>
struct JointEfforts {
  std::array<S, N> effort_Nm_or_N{};  // joint i torque [N m] (revolute) or force [N] (prismatic)
};

template <typename S, int N>
struct JointEffortsMessage {
  static_assert(N >= 1 && N <= 2 * static_cast<int>(kMaxFramesPerMessage), "joint count");
  using Value = JointEfforts<S, N>;
  static constexpr unsigned kJointsPerFrame = 2;
  static constexpr MessageSpec kSpec{"JointEfforts", ge::kJointEfforts, 3, Sender::kBoomSensor,
                                     static_cast<std::uint8_t>((N + 1) / 2)};
  static constexpr SignalSpec kEffort[kJointsPerFrame] = {
      {16, 24, true, 0.1, 0.0, -800000.0, 800000.0},
      {40, 24, true, 0.1, 0.0, -800000.0, 800000.0},
  };

  static EncodeStatus pack(const Value& v, unsigned k, Payload& d) {
    return put_joint_pair(d, k, kEffort, v.effort_Nm_or_N);
  }

  static void unpack(const Payload& d, unsigned k, Value& v, bool& out_of_range) {
    get_joint_pair(d, k, kEffort, v.effort_Nm_or_N, out_of_range);
  }
};

}  // namespace boomrt::can
