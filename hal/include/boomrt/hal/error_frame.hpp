#pragma once
// Error frames as SocketCAN reports them (linux/can/error.h): the class bits sit in
// the identifier, details in the payload. Kept here without OS headers so the
// in-process bus carries and classifies error frames exactly like the kernel's.
#include <cstdint>

#include "boomrt/can/frame.hpp"
#include "boomrt/hal/can_counters.hpp"

namespace boomrt::hal {

namespace err {
// Error classes (the id bits of an error frame); values equal CAN_ERR_* in linux/can/error.h.
constexpr std::uint32_t kTxTimeout = 0x001U;
constexpr std::uint32_t kLostArbitration = 0x002U;
constexpr std::uint32_t kController = 0x004U;
constexpr std::uint32_t kProtocol = 0x008U;
constexpr std::uint32_t kTransceiver = 0x010U;
constexpr std::uint32_t kNoAck = 0x020U;
constexpr std::uint32_t kBusOff = 0x040U;
constexpr std::uint32_t kBusError = 0x080U;
constexpr std::uint32_t kRestarted = 0x100U;
constexpr std::uint32_t kAllClasses = 0x1FFU;
// What boomrt asks for by default: bus-off, controller problems and the restart that ends bus-off.
constexpr std::uint32_t kDefaultMask = kBusOff | kController | kRestarted;
// data[1] of a controller-problem frame (CAN_ERR_CRTL_*).
constexpr std::uint8_t kCtrlRxOverflow = 0x01U;
constexpr std::uint8_t kCtrlTxOverflow = 0x02U;
constexpr std::uint8_t kCtrlRxWarning = 0x04U;
constexpr std::uint8_t kCtrlTxWarning = 0x08U;
constexpr std::uint8_t kCtrlRxPassive = 0x10U;
constexpr std::uint8_t kCtrlTxPassive = 0x20U;
constexpr std::uint8_t kCtrlActive = 0x40U;
}  // namespace err

// Bumps the class counters of one error frame and tracks bus-off (set by a bus-off
// frame, cleared by a restarted frame). Non-error frames are ignored.
void count_error_frame(const can::Frame& frame, CanCounters& counters, bool& bus_off) noexcept;

}  // namespace boomrt::hal
