#include "boomrt/hal/can_bus.hpp"

namespace boomrt::hal {

bool valid_for_send(const can::Frame& frame) noexcept {
  if (frame.dlc > 8U || frame.error()) return false;
  const std::uint32_t width = frame.extended() ? 0x1FFFFFFFU : 0x7FFU;
  return (frame.id & ~width) == 0U;
}

}  // namespace boomrt::hal
