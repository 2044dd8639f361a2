#pragma once
// The machine file a tool loads when given none: f450_boom.toml in the data
// directory that sits beside the running executable as the install layout has it
// (<bindir>/../share/boomrt/config). The build tree mirrors that layout next to each
// tool, so built and installed tools find their own copy; never a source-tree path.
#include <string>

#include "boomrt/machine_file/config_error.hpp"

namespace boomrt::config {

inline constexpr const char* kDefaultMachineFileName = "f450_boom.toml";

// The default machine file's path for this executable, whether or not it exists.
std::string default_machine_file_path();

// The default machine file if it exists; else false with an error naming the path
// tried and what to do instead.
bool find_default_machine_file(std::string& path, ConfigError& err);

// The machine file a tool runs on: `path` as given, or the default one when it is
// empty (path is set to it), and its joint count; false with the error otherwise.
bool machine_file_and_joint_count(std::string& path, int& joints, ConfigError& err);

}  // namespace boomrt::config
