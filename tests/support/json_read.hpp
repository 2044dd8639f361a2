#pragma once
// The tests read the tools' JSON (stdout of --json, summary.json) with a real
// parser, so they depend on what the tool says, never on how it spaces or spells
// its numbers.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace boomrt::test {

using Json = nlohmann::json;

// The JSON document in text; a discarded value (is_discarded()) when it is not one,
// with a test failure that shows the text.
Json parse_json(const std::string& text);

// The JSON document in the file at path; a discarded value and a test failure when
// the file is missing or not JSON.
Json read_json_file(const std::string& path);

// A number of the document, null as NaN (the tools write a quantity they could not
// compute as null); a test failure and NaN when the value is neither.
double number_or_nan(const Json& value);

// An array of numbers (booleans as 1 and 0); a test failure and an empty vector
// when the value is something else.
std::vector<double> numbers(const Json& value);

}  // namespace boomrt::test
