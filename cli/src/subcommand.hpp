#pragma once
// The front every subcommand shares: its options parsed, --help answered, the
// machine file found, and the run dispatched on the file's joint count.
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "boomrt/sim/machine_loader.hpp"
#include "cli_args.hpp"
#include "machine_file_arg.hpp"

namespace boomrt::cli {

// Parses argv[2..) into `args` and answers --help. Empty to go on, else the exit
// code (a bad command line is one line on stderr naming the option).
inline std::optional<int> parse_subcommand(const char* command, int argc, char** argv,
                                           const std::vector<OptionSpec>& options, void (*print_help)(),
                                           Args& args) {
  std::string error;
  if (!args.parse(argc, argv, 2, options, error)) {
    std::fprintf(stderr, "boomrt %s: %s (see boomrt %s --help)\n", command, error.c_str(), command);
    return kUsageExitCode;
  }
  if (args.has("help")) {
    print_help();
    return 0;
  }
  return std::nullopt;
}

// parse_subcommand, then Run{args, machine file}.operator()<N>() for the file's
// joint count. `required` options must be given.
template <typename Run>
int run_subcommand(const char* command, int argc, char** argv, const std::vector<OptionSpec>& options,
                   void (*print_help)(), const std::vector<const char*>& required = {}) {
  Args args;
  if (const auto done = parse_subcommand(command, argc, argv, options, print_help, args)) return *done;
  for (const char* name : required) {
    if (!args.has(name)) {
      std::fprintf(stderr, "boomrt %s: --%s is required (see --help)\n", command, name);
      return kUsageExitCode;
    }
  }
  std::string path;
  if (!machine_file_arg(args, path)) return config::kConfigExitCode;
  return with_joint_count(path, Run{args, path});
}

}  // namespace boomrt::cli
