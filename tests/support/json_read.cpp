#include "json_read.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "temp_files.hpp"

namespace boomrt::test {

Json parse_json(const std::string& text) {
  Json j = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) ADD_FAILURE() << "not a JSON document: '" << text << "'";
  return j;
}

Json read_json_file(const std::string& path) {
  const std::string text = read_file(path);
  if (text.empty()) {
    ADD_FAILURE() << path << ": missing or empty";
    return Json(Json::value_t::discarded);
  }
  return parse_json(text);
}

double number_or_nan(const Json& value) {
  if (value.is_number()) return value.get<double>();
  if (!value.is_null()) ADD_FAILURE() << "not a number or null: " << value.dump();
  return std::nan("");
}

std::vector<double> numbers(const Json& value) {
  std::vector<double> out;
  if (!value.is_array()) {
    ADD_FAILURE() << "not an array: " << value.dump();
    return out;
  }
  for (const Json& v : value) {
    if (v.is_boolean()) {
      out.push_back(v.get<bool>() ? 1.0 : 0.0);
    } else {
      out.push_back(number_or_nan(v));
    }
  }
  return out;
}

}  // namespace boomrt::test
