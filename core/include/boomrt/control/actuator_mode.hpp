#pragma once
// What the controller asks of the actuators, in the controller's own terms. The CAN
// command's mode (can::CommandMode) is the wire's encoding of it; the ECU's CAN side
// maps one to the other (ecu/actuator_mode_wire.hpp), nothing else speaks the wire's.
#include <cstdint>

namespace boomrt::control {

enum class ActuatorMode : std::uint8_t {
  kDisabled,  // actuators off (valves closed)
  kEffort,    // apply the commanded joint efforts
  kHold,      // valves / brakes lock every joint; efforts ignored
};

}  // namespace boomrt::control
