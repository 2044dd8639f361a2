#include "boomrt/hal/can_filter.hpp"

namespace boomrt::hal {
namespace {
constexpr std::uint32_t kStdMask = 0x7FFU;
constexpr std::uint32_t kExtMask = 0x1FFFFFFFU;
}  // namespace

bool CanFilterList::add(const CanIdFilter& filter) noexcept {
  const std::uint32_t width = filter.extended ? kExtMask : kStdMask;
  if (size_ >= kMaxFilters) return false;
  if ((filter.id & ~width) != 0U || (filter.mask & ~width) != 0U) return false;
  if (filter.expected_dlc != CanIdFilter::kAnyDlc && filter.expected_dlc > 8U) return false;
  filters_[size_++] = filter;
  return true;
}

bool CanFilterList::add_exact(std::uint32_t id, bool extended, std::uint8_t expected_dlc) noexcept {
  CanIdFilter f;
  f.id = id;
  f.mask = extended ? kExtMask : kStdMask;
  f.extended = extended;
  f.expected_dlc = expected_dlc;
  return add(f);
}

const CanIdFilter* CanFilterList::match(const can::Frame& frame) const noexcept {
  for (std::size_t i = 0; i < size_; ++i) {
    const CanIdFilter& f = filters_[i];
    if (f.extended == frame.extended() && ((frame.id ^ f.id) & f.mask) == 0U) return &f;
  }
  return nullptr;
}

RxClass classify(const CanFilterList& filters, const can::Frame& frame) noexcept {
  if (frame.error()) return RxClass::kError;
  if (frame.dlc > 8U) return RxClass::kMalformed;
  const CanIdFilter* f = filters.match(frame);
  if (f == nullptr) return RxClass::kForeign;
  // Remote frames carry no data: boomrt never requests, so they are counted, not served.
  if (frame.remote()) return RxClass::kRemote;
  if (f->expected_dlc != CanIdFilter::kAnyDlc && frame.dlc != f->expected_dlc) return RxClass::kWrongDlc;
  return RxClass::kAccept;
}

}  // namespace boomrt::hal
