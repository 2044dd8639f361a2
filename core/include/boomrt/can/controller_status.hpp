#pragma once
// Controller status, ECU -> bus. Byte 1 bits 4-7: mode; bytes 2-3: fault code
// (uint16, 0 = none); bytes 4-7: overrun count (uint32, monotonic, wraps at 2^32).
#include <cstdint>

#include "boomrt/can/message_codec.hpp"

namespace boomrt::can {

enum class ControllerMode : std::uint8_t {
  kInit = 0,
  kStandby = 1,
  kActive = 2,
  kDegraded = 3,
  kSafeStop = 4,
  kFault = 5,
};
constexpr std::uint8_t kControllerModeMax = 5;

struct ControllerStatus {
  ControllerMode mode = ControllerMode::kInit;
  std::uint16_t fault_code = 0;
  std::uint32_t overrun_count = 0;
};

struct ControllerStatusMessage {
  using Value = ControllerStatus;
  static constexpr MessageSpec kSpec{"ControllerStatus", ge::kControllerStatus, 6, Sender::kEcu, 1};
  static constexpr SignalSpec kMode{12, 4, false, 1.0, 0.0, 0.0, 5.0};
  static constexpr SignalSpec kFaultCode{16, 16, false, 1.0, 0.0, 0.0, 65535.0};
  static constexpr SignalSpec kOverrunCount{32, 32, false, 1.0, 0.0, 0.0, 4294967295.0};

  static EncodeStatus pack(const Value& v, unsigned /*frame*/, Payload& d) {
    EncodeStatus st = EncodeStatus::kOk;
    auto mode = static_cast<std::uint8_t>(v.mode);
    if (mode > kControllerModeMax) {
      mode = static_cast<std::uint8_t>(ControllerMode::kFault);  // unknown mode: report a fault
      st = EncodeStatus::kSaturated;
    }
    put_raw(d, kMode, mode);
    put_raw(d, kFaultCode, v.fault_code);
    put_raw(d, kOverrunCount, v.overrun_count);
    return st;
  }

  static void unpack(const Payload& d, unsigned /*frame*/, Value& v, bool& out_of_range) {
    const auto mode = static_cast<std::uint8_t>(get_raw(d, kMode));
    if (mode > kControllerModeMax) {
      v.mode = ControllerMode::kFault;
      out_of_range = true;
    } else {
      v.mode = static_cast<ControllerMode>(mode);
    }
    v.fault_code = static_cast<std::uint16_t>(get_raw(d, kFaultCode));
    v.overrun_count = static_cast<std::uint32_t>(get_raw(d, kOverrunCount));
  }
};

}  // namespace boomrt::can
