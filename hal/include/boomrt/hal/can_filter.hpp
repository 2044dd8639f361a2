#pragma once
// Which identifiers an endpoint accepts, and what length each must have. The same
// list programs the kernel (CAN_RAW_FILTER) and the software check after it, so a
// frame is classified identically on SocketCAN and on the in-process bus.
#include <array>
#include <cstddef>
#include <cstdint>

#include "boomrt/can/frame.hpp"

namespace boomrt::hal {

struct CanIdFilter {
  static constexpr std::uint8_t kAnyDlc = 0xFF;
  std::uint32_t id = 0;          // without flag bits
  std::uint32_t mask = 0x1FFFFFFFU;  // bits of id that must match
  bool extended = true;          // 29-bit (J1939) identifier
  std::uint8_t expected_dlc = kAnyDlc;  // 0..8, or kAnyDlc
};

class CanFilterList {
 public:
  static constexpr std::size_t kMaxFilters = 32;

  // false (and the list unchanged) when full or the filter is out of range.
  bool add(const CanIdFilter& filter) noexcept;
  // Exact-id convenience: one boomrt message id with its fixed length.
  bool add_exact(std::uint32_t id, bool extended, std::uint8_t expected_dlc) noexcept;
  void clear() noexcept { size_ = 0; }

  std::size_t size() const noexcept { return size_; }
  bool empty() const noexcept { return size_ == 0; }
  const CanIdFilter& operator[](std::size_t i) const noexcept { return filters_[i]; }

  // The first filter whose id/mask/format matches, or nullptr. An empty list matches nothing.
  const CanIdFilter* match(const can::Frame& frame) const noexcept;

 private:
  std::array<CanIdFilter, kMaxFilters> filters_{};
  std::size_t size_ = 0;
};

// What the receive path does with one frame that came off the wire.
enum class RxClass : std::uint8_t {
  kAccept,      // data frame for us with the expected length
  kForeign,     // no filter matches
  kWrongDlc,
  kRemote,
  kError,       // error frame: goes to the error classifier, never to the caller
  kMalformed,   // dlc > 8
};

RxClass classify(const CanFilterList& filters, const can::Frame& frame) noexcept;

}  // namespace boomrt::hal
