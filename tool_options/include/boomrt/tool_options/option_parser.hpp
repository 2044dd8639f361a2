#pragma once
// Options of a boomrt tool: `--name value` or `--name=value`, flags, and `-h` for
// `--help`. A value may start with '-' (`--q -0.5,0.2`, a negative number) unless
// it starts with "--". Every problem is one message naming the option; the tools
// print it on one line and exit with kUsageExitCode.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace boomrt::tool_options {

inline constexpr int kUsageExitCode = 2;

struct OptionSpec {
  std::string name;   // without the leading "--"
  bool takes_value;
  std::string help;
};

class Args {
 public:
  // Parses argv[first..argc). False with `error` set on unknown options, missing
  // or unexpected values, and options given twice.
  bool parse(int argc, const char* const* argv, int first, const std::vector<OptionSpec>& specs,
             std::string& error);

  bool has(const std::string& name) const { return values_.count(name) != 0; }
  std::optional<std::string> value(const std::string& name) const;

 private:
  std::map<std::string, std::string> values_;
};

// Where a number option must lie; `what` ends the message: "--rate: 'x' is not WHAT".
struct NumberRange {
  double min;
  double max;
  bool min_open;  // (min, max] instead of [min, max]
  const char* what;
};

// Option `name` as a number in `range`; `out` is left as it is when the option is absent.
bool read_double(const Args& args, const std::string& name, const NumberRange& range, double& out,
                 std::string& error);
// Option `name` as an integer in [min, max]; `out` is left as it is when absent.
bool read_int(const Args& args, const std::string& name, long min, long max, const char* what, int& out,
              std::string& error);

// A tool's front door: parses argv[first..argc) into `args` and answers --help (the
// usage on stdout) and --version ("TOOL VERSION"). Empty to go on; else the exit
// code, with a bad command line reported by usage_error().
std::optional<int> parse_or_answer(const char* tool, const char* usage, const char* version, int argc,
                                   const char* const* argv, int first, const std::vector<OptionSpec>& specs,
                                   Args& args);
// Prints "TOOL: ERROR (usage: TOOL --help)" on one line of stderr; returns kUsageExitCode.
int usage_error(const char* tool, const std::string& error);

// The options as help lines: "  --name VALUE   help".
std::string usage_lines(const std::vector<OptionSpec>& specs);

}  // namespace boomrt::tool_options
