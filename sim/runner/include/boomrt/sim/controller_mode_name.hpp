#pragma once
// The ECU's ControllerStatus mode as run summaries and digests name it.
#include "boomrt/can/controller_status.hpp"

namespace boomrt::cli {

// "init", "standby", "run", "hold", "safe-stop", "fault".
const char* controller_mode_name(can::ControllerMode m);

}  // namespace boomrt::cli
