#pragma once
// Joint commands, ECU -> boom. Two joints per frame, frame k carries joints 2k and
// 2k+1 (group extension 0x20 + k), all frames of one command with the same alive
// counter and the same mode. Effort: 24-bit signed, 0.1 N m (revolute) or 0.1 N
// (prismatic) per bit, range +-800 kN m. Byte 1 bits 4-7: the command mode; an
// actuator drives its joint only in kEffort.
#include <array>
#include <cstdint>

#include "boomrt/can/joint_pairs.hpp"
#include "boomrt/can/message_codec.hpp"

namespace boomrt::can {

enum class CommandMode : std::uint8_t {
  kDisabled = 0,  // actuators off (valves closed)
  kEffort = 1,    // apply the commanded joint efforts
  kHold = 2,      // valves / brakes lock every joint; efforts ignored (the ECU sends 0)
};
constexpr std::uint8_t kCommandModeMax = 2;

template <typename S, int N>
struct JointCommands {
  std::array<S, N> effort_Nm_or_N{};  // joint i torque [N m] (revolute) or force [N]
  CommandMode mode = CommandMode::kDisabled;
};

template <typename S, int N>
struct JointCommandsMessage {
  static_assert(N >= 1 && N <= 2 * static_cast<int>(kMaxFramesPerMessage), "joint count");
  using Value = JointCommands<S, N>;
  static constexpr unsigned kJointsPerFrame = 2;
  static constexpr MessageSpec kSpec{"JointCommands", ge::kJointCommands, 2, Sender::kEcu,
                                     static_cast<std::uint8_t>((N + 1) / 2)};
  static constexpr SignalSpec kMode{12, 4, false, 1.0, 0.0, 0.0, 2.0};
  static constexpr SignalSpec kEffort[kJointsPerFrame] = {
      {16, 24, true, 0.1, 0.0, -800000.0, 800000.0},
      {40, 24, true, 0.1, 0.0, -800000.0, 800000.0},
  };

  static EncodeStatus pack(const Value& v, unsigned k, Payload& d) {
    auto mode = static_cast<std::uint8_t>(v.mode);
    EncodeStatus st = EncodeStatus::kOk;
    if (mode > kCommandModeMax) {  // a value cast into the enum: send the safe mode, report it
      mode = static_cast<std::uint8_t>(CommandMode::kDisabled);
      st = EncodeStatus::kSaturated;
    }
    put_raw(d, kMode, mode);
    return worst(st, put_joint_pair(d, k, kEffort, v.effort_Nm_or_N));
  }

  static void unpack(const Payload& d, unsigned k, Value& v, bool& out_of_range) {
    const auto mode = static_cast<std::uint8_t>(get_raw(d, kMode));
    if (mode > kCommandModeMax) {
      v.mode = CommandMode::kDisabled;  // unknown mode: the safe one
      out_of_range = true;
    } else {
      v.mode = static_cast<CommandMode>(mode);
    }
    get_joint_pair(d, k, kEffort, v.effort_Nm_or_N, out_of_range);
  }
};

}  // namespace boomrt::can
