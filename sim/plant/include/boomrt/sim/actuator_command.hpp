#pragma once
// What the plant's actuators are told, in the plant's own terms. The CAN command
// (can::JointCommands) is the wire's encoding of it; the boom's CAN node maps one to
// the other (sim/actuator_mode_wire.hpp), the plant never sees the wire's.
#include <array>
#include <cstdint>

namespace boomrt::sim {

enum class ActuatorMode : std::uint8_t {
  kDisabled,  // actuators off (valves closed): every joint locked
  kEffort,    // the commanded joint efforts drive the joints
  kHold,      // load-holding valves / brakes lock every joint; efforts ignored
};

template <int N>
struct ActuatorCommand {
  std::array<double, N> effort_Nm_or_N{};  // joint i torque [N m] (revolute) or force [N]
  ActuatorMode mode = ActuatorMode::kDisabled;
};

}  // namespace boomrt::sim
