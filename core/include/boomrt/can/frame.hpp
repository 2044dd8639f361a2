#pragma once
// A classic CAN frame as boomrt's codec and HAL exchange it. Plain data: the codec
// fills and reads it, the HAL backends move it to and from the wire.
#include <array>
#include <cstdint>

namespace boomrt::can {

struct Frame {
  static constexpr std::uint8_t kExtended = 1U << 0;  // 29-bit identifier
  static constexpr std::uint8_t kRemote = 1U << 1;    // remote transmission request
  static constexpr std::uint8_t kError = 1U << 2;     // error frame (SocketCAN CAN_ERR_FLAG)

  std::uint32_t id = 0;        // 29-bit (kExtended) or 11-bit identifier, no flag bits
  std::uint8_t dlc = 0;        // 0..8
  std::uint8_t flags = 0;      // kExtended | kRemote | kError
  std::array<std::uint8_t, 8> data{};
  std::uint64_t timestamp_us = 0;  // receive time from the backend's clock; 0 when unknown

  bool extended() const { return (flags & kExtended) != 0; }
  bool remote() const { return (flags & kRemote) != 0; }
  bool error() const { return (flags & kError) != 0; }
};

}  // namespace boomrt::can
