#pragma once
// The controller's actuator mode on the wire and back: the one place the executive's
// control::ActuatorMode meets JointCommands' can::CommandMode.
#include "boomrt/can/joint_commands.hpp"
#include "boomrt/control/actuator_mode.hpp"

namespace boomrt::ecu {

// A value outside the enum (a cast) goes out as the safe mode, kDisabled.
constexpr can::CommandMode to_wire(control::ActuatorMode m) {
  switch (m) {
    case control::ActuatorMode::kDisabled: return can::CommandMode::kDisabled;
    case control::ActuatorMode::kEffort: return can::CommandMode::kEffort;
    case control::ActuatorMode::kHold: return can::CommandMode::kHold;
  }
  return can::CommandMode::kDisabled;
}

// False for a wire value the enum does not name; `out` is then left as it was.
constexpr bool from_wire(can::CommandMode w, control::ActuatorMode& out) {
  switch (w) {
    case can::CommandMode::kDisabled: out = control::ActuatorMode::kDisabled; return true;
    case can::CommandMode::kEffort: out = control::ActuatorMode::kEffort; return true;
    case can::CommandMode::kHold: out = control::ActuatorMode::kHold; return true;
  }
  return false;
}

}  // namespace boomrt::ecu
