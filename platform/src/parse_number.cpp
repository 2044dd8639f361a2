#include "boomrt/platform/parse_number.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace boomrt::platform {

bool parse_double(const char* text, double& out) noexcept {
  if (text == nullptr || *text == '\0') return false;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (errno != 0 || end == text || *end != '\0' || !std::isfinite(v)) return false;
  out = v;
  return true;
}

bool parse_int(const char* text, long min, long max, int& out) noexcept {
  if (text == nullptr || *text == '\0') return false;
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (errno != 0 || end == text || *end != '\0' || v < min || v > max) return false;
  out = static_cast<int>(v);
  return true;
}

}  // namespace boomrt::platform
