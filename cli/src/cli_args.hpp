#pragma once
// The boomrt tool's command line: the options parser and number reading every boomrt
// tool shares (tool_options/), under the names the subcommands use.
#include "boomrt/tool_options/number_text.hpp"
#include "boomrt/tool_options/option_parser.hpp"

namespace boomrt::cli {

using tool_options::Args;
using tool_options::kUsageExitCode;
using tool_options::NumberRange;
using tool_options::OptionSpec;
using tool_options::parse_number_list;
using tool_options::usage_lines;

inline bool parse_number(const std::string& text, double& out) { return tool_options::parse_double(text, out); }

}  // namespace boomrt::cli
