#pragma once
// The machine file a subcommand reads: --config FILE, else the default machine file
// beside the installed or built tool (boomrt/machine_file/default_machine_file.hpp).
#include <cstdio>
#include <string>

#include "boomrt/machine_file/config_error.hpp"
#include "boomrt/machine_file/default_machine_file.hpp"
#include "cli_args.hpp"

namespace boomrt::cli {

inline constexpr const char* kConfigOptionHelp =
    "machine file (TOML; default: share/boomrt/config/f450_boom.toml of the install or build tree)";

// False, with the message printed, when --config is absent and no default file exists.
inline bool machine_file_arg(const Args& args, std::string& path) {
  if (const auto given = args.value("config")) {
    path = *given;
    return true;
  }
  config::ConfigError err;
  if (config::find_default_machine_file(path, err)) return true;
  std::fprintf(stderr, "boomrt: %s\n", err.to_string().c_str());
  return false;
}

}  // namespace boomrt::cli
