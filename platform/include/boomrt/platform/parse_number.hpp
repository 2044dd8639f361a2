#pragma once
// Strict parsing of command-line numbers for the platform tools: the whole text
// must be the number (no trailing garbage, no NaN/inf, no overflow).
namespace boomrt::platform {

bool parse_double(const char* text, double& out) noexcept;
// An integer in [min, max].
bool parse_int(const char* text, long min, long max, int& out) noexcept;

}  // namespace boomrt::platform
