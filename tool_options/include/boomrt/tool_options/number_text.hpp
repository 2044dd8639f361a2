#pragma once
// Numbers on a command line, read with std::from_chars: the same digits mean the
// same number whatever the process locale. The whole text must be the number: an
// optional '+' or '-', decimal digits, a '.' and an exponent; hex (0x10), spaces
// before or after, nan, inf, an empty text and a value beyond the double's range are
// refused.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace boomrt::tool_options {

bool parse_double(std::string_view text, double& out) noexcept;
// A decimal integer in [min, max].
bool parse_int(std::string_view text, long min, long max, int& out) noexcept;

// "v1,v2,...": exactly `want` numbers. False with `error` naming the option and the
// entry ("--q: 'abc' is not a finite number (entry 2)").
bool parse_number_list(const std::string& option, std::string_view text, std::size_t want,
                       std::vector<double>& out, std::string& error);

}  // namespace boomrt::tool_options
