#pragma once
// Result of every CAN HAL call. The real-time loop branches on these; nothing throws.
#include <cstdint>

namespace boomrt::hal {

enum class CanStatus : std::uint8_t {
  kOk = 0,
  kNoBuffer,            // TX queue full (ENOBUFS): frame dropped, counted, never blocked on
  kWouldBlock,          // socket send buffer full (EAGAIN): frame dropped, counted
  kLinkDown,            // interface down (ENETDOWN) or reopen pending; the backend retries by itself
  kInvalidFrame,        // dlc > 8, id out of range, error flag on a frame to send
  kInvalidArgument,     // null buffer, too many filters, bad configuration value
  kNameTooLong,         // interface name does not fit IFNAMSIZ (terminator included)
  kNoSuchInterface,     // no network interface of that name
  kNotCanInterface,     // the interface exists but is not a CAN device
  kCanUnsupported,      // the kernel has no PF_CAN / CAN_RAW (EAFNOSUPPORT, EPROTONOSUPPORT)
  kPermissionDenied,    // EPERM / EACCES
  kNotOpen,             // open() never succeeded
  kBusFull,             // in-process bus: no free node slot
  kSystemError,         // any other errno; see the backend's last_errno()
};

// A fixed string for logs and test tables; never null.
const char* to_string(CanStatus status) noexcept;

}  // namespace boomrt::hal
