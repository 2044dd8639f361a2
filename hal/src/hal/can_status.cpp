#include "boomrt/hal/can_status.hpp"

namespace boomrt::hal {

const char* to_string(CanStatus status) noexcept {
  switch (status) {
    case CanStatus::kOk: return "ok";
    case CanStatus::kNoBuffer: return "tx queue full (ENOBUFS)";
    case CanStatus::kWouldBlock: return "send buffer full (EAGAIN)";
    case CanStatus::kLinkDown: return "link down";
    case CanStatus::kInvalidFrame: return "invalid frame";
    case CanStatus::kInvalidArgument: return "invalid argument";
    case CanStatus::kNameTooLong: return "interface name too long";
    case CanStatus::kNoSuchInterface: return "no such interface";
    case CanStatus::kNotCanInterface: return "not a CAN interface";
    case CanStatus::kCanUnsupported: return "kernel has no CAN_RAW support";
    case CanStatus::kPermissionDenied: return "permission denied";
    case CanStatus::kNotOpen: return "not open";
    case CanStatus::kBusFull: return "in-process bus full";
    case CanStatus::kSystemError: return "system error";
  }
  return "unknown status";
}

}  // namespace boomrt::hal
