#include "boomrt/platform/tick.hpp"

namespace boomrt::platform {

const char* to_string(TickStatus status) noexcept {
  switch (status) {
    case TickStatus::kOk: return "ok";
    case TickStatus::kDegraded: return "degraded";
    case TickStatus::kError: return "error";
    case TickStatus::kStop: return "stop";
  }
  return "?";
}

}  // namespace boomrt::platform
