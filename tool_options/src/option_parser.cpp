#include "boomrt/tool_options/option_parser.hpp"

#include <cstdio>

#include "boomrt/tool_options/number_text.hpp"

namespace boomrt::tool_options {
namespace {

const OptionSpec* find_spec(const std::vector<OptionSpec>& specs, const std::string& name) {
  for (const OptionSpec& s : specs) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

}  // namespace

bool Args::parse(int argc, const char* const* argv, int first, const std::vector<OptionSpec>& specs,
                 std::string& error) {
  for (int i = first; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "-h" && find_spec(specs, "help") != nullptr) arg = "--help";
    if (arg.rfind("--", 0) != 0 || arg.size() == 2) {
      error = "unexpected argument '" + arg + "' (options start with --)";
      return false;
    }
    std::string name = arg.substr(2);
    std::optional<std::string> inline_value;
    const auto eq = name.find('=');
    if (eq != std::string::npos) {
      inline_value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    const OptionSpec* spec = find_spec(specs, name);
    if (spec == nullptr) {
      error = "unknown option --" + name;
      return false;
    }
    if (values_.count(name) != 0) {
      error = "option --" + name + " given twice";
      return false;
    }
    if (!spec->takes_value) {
      if (inline_value) {
        error = "option --" + name + " takes no value";
        return false;
      }
      values_[name] = "";
      continue;
    }
    if (inline_value) {
      values_[name] = *inline_value;
      continue;
    }
    if (i + 1 >= argc) {
      error = "option --" + name + " needs a value";
      return false;
    }
    // The next word is the value even when it starts with '-' (negative numbers),
    // unless it is itself an option.
    const std::string next = argv[i + 1];
    if (next.rfind("--", 0) == 0) {
      error = "option --" + name + " needs a value (got option " + next + ")";
      return false;
    }
    values_[name] = next;
    ++i;
  }
  return true;
}

std::optional<std::string> Args::value(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

bool read_double(const Args& args, const std::string& name, const NumberRange& range, double& out,
                 std::string& error) {
  const auto text = args.value(name);
  if (!text) return true;
  double v = 0;
  if (!parse_double(*text, v) || !(range.min_open ? v > range.min : v >= range.min) || !(v <= range.max)) {
    error = "--" + name + ": '" + *text + "' is not " + range.what;
    return false;
  }
  out = v;
  return true;
}

bool read_int(const Args& args, const std::string& name, long min, long max, const char* what, int& out,
              std::string& error) {
  const auto text = args.value(name);
  if (!text) return true;
  if (!parse_int(*text, min, max, out)) {
    error = "--" + name + ": '" + *text + "' is not " + what;
    return false;
  }
  return true;
}

std::optional<int> parse_or_answer(const char* tool, const char* usage, const char* version, int argc,
                                   const char* const* argv, int first, const std::vector<OptionSpec>& specs,
                                   Args& args) {
  std::string error;
  if (!args.parse(argc, argv, first, specs, error)) return usage_error(tool, error);
  if (args.has("help")) {
    std::fputs(usage, stdout);
    return 0;
  }
  if (args.has("version")) {
    std::printf("%s %s\n", tool, version);
    return 0;
  }
  return std::nullopt;
}

int usage_error(const char* tool, const std::string& error) {
  std::fprintf(stderr, "%s: %s (usage: %s --help)\n", tool, error.c_str(), tool);
  return kUsageExitCode;
}

std::string usage_lines(const std::vector<OptionSpec>& specs) {
  std::string s;
  for (const OptionSpec& o : specs) {
    std::string left = "  --" + o.name + (o.takes_value ? " VALUE" : "");
    if (left.size() < 28) left.resize(28, ' ');
    s += left + " " + o.help + "\n";
  }
  return s;
}

}  // namespace boomrt::tool_options
