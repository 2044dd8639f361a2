#pragma once
// Reading fields out of the tool's one-line JSON in tests, with the precision it was
// written with (strtod of 17 significant digits gives the same double back).
#include <cstdlib>
#include <regex>
#include <string>
#include <vector>

namespace boomrt::test {

// The entries of the array under "key" (its first match), booleans as 1 and 0.
inline std::vector<double> json_array(const std::string& json, const std::string& key) {
  const std::regex re("\"" + key + "\":\\[([^\\]]*)\\]");
  std::smatch m;
  std::vector<double> out;
  if (!std::regex_search(json, m, re)) return out;
  const std::string body = m[1];
  std::size_t start = 0;
  while (start < body.size()) {
    std::size_t comma = body.find(',', start);
    if (comma == std::string::npos) comma = body.size();
    const std::string item = body.substr(start, comma - start);
    out.push_back(item == "true" ? 1.0 : item == "false" ? 0.0 : std::strtod(item.c_str(), nullptr));
    start = comma + 1;
  }
  return out;
}

}  // namespace boomrt::test
