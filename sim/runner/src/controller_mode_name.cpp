#include "boomrt/sim/controller_mode_name.hpp"

namespace boomrt::cli {

const char* controller_mode_name(can::ControllerMode m) {
  switch (m) {
    case can::ControllerMode::kInit: return "init";
    case can::ControllerMode::kStandby: return "standby";
    case can::ControllerMode::kActive: return "run";
    case can::ControllerMode::kDegraded: return "hold";
    case can::ControllerMode::kSafeStop: return "safe-stop";
    case can::ControllerMode::kFault: return "fault";
  }
  return "?";
}

}  // namespace boomrt::cli
