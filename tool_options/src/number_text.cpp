#include "boomrt/tool_options/number_text.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

namespace boomrt::tool_options {
namespace {

// from_chars takes no '+'; a single one before a digit or '.' is still a number.
std::string_view without_plus(std::string_view text) noexcept {
  if (text.size() > 1 && text[0] == '+' && text[1] != '-' && text[1] != '+') text.remove_prefix(1);
  return text;
}

}  // namespace

bool parse_double(std::string_view text, double& out) noexcept {
  text = without_plus(text);
  if (text.empty()) return false;
  double v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v, std::chars_format::general);
  if (ec != std::errc() || ptr != end || !std::isfinite(v)) return false;
  out = v;
  return true;
}

bool parse_int(std::string_view text, long min, long max, int& out) noexcept {
  text = without_plus(text);
  if (text.empty()) return false;
  long v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v, 10);
  if (ec != std::errc() || ptr != end || v < min || v > max) return false;
  out = static_cast<int>(v);
  return true;
}

bool parse_number_list(const std::string& option, std::string_view text, std::size_t want,
                       std::vector<double>& out, std::string& error) {
  out.clear();
  while (true) {
    const std::size_t comma = text.find(',');
    const std::string_view item = text.substr(0, comma);
    double v = 0;
    if (!parse_double(item, v)) {
      error = "--" + option + ": '" + std::string(item) + "' is not a finite number (entry " +
              std::to_string(out.size() + 1) + ")";
      return false;
    }
    out.push_back(v);
    if (comma == std::string_view::npos) break;
    text.remove_prefix(comma + 1);
  }
  if (out.size() != want) {
    error = "--" + option + ": expected " + std::to_string(want) + " comma-separated numbers, got " +
            std::to_string(out.size());
    return false;
  }
  return true;
}

}  // namespace boomrt::tool_options
