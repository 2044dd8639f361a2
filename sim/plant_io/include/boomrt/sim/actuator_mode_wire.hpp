#pragma once
// The plant's actuator mode on the wire and back: the one place the boom's CAN node
// turns JointCommands' can::CommandMode into the plant's sim::ActuatorMode.
#include "boomrt/can/joint_commands.hpp"
#include "boomrt/sim/actuator_command.hpp"

namespace boomrt::sim {

// False for a wire value the enum does not name (the node counts it as a rejection);
// `out` is then left as it was.
constexpr bool from_wire(can::CommandMode w, ActuatorMode& out) {
  switch (w) {
    case can::CommandMode::kDisabled: out = ActuatorMode::kDisabled; return true;
    case can::CommandMode::kEffort: out = ActuatorMode::kEffort; return true;
    case can::CommandMode::kHold: out = ActuatorMode::kHold; return true;
  }
  return false;
}

// A value outside the enum (a cast) goes out as the safe mode, kDisabled.
constexpr can::CommandMode to_wire(ActuatorMode m) {
  switch (m) {
    case ActuatorMode::kDisabled: return can::CommandMode::kDisabled;
    case ActuatorMode::kEffort: return can::CommandMode::kEffort;
    case ActuatorMode::kHold: return can::CommandMode::kHold;
  }
  return can::CommandMode::kDisabled;
}

}  // namespace boomrt::sim
