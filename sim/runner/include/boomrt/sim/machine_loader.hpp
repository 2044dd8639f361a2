#pragma once
// Loads a machine file for the joint count the file declares, so one binary serves
// the paper's 4-joint boom and the default 5-joint boom (one instantiation each).
#include <cstdio>
#include <string>

#include "boomrt/dynamics/model.hpp"
#include "boomrt/machine_file/machine_config.hpp"

namespace boomrt::cli {

template <int N>
struct LoadedMachine {
  config::MachineConfig<N> config{};
  Model<double, N> model{};
};

template <int N>
bool load_machine(const std::string& path, LoadedMachine<N>& out) {
  config::ConfigError err;
  if (!config::load_machine<N>(path, out.config, err) ||
      !config::build_model_from<N>(out.config, out.model, err)) {
    std::fprintf(stderr, "boomrt: %s\n", err.to_string().c_str());
    return false;
  }
  return true;
}

// Calls run.template operator()<N>() for the file's joint count (4 or 5).
// Returns the exit code.
template <typename Run>
int with_joint_count(const std::string& path, Run&& run) {
  config::ConfigError err;
  int count = 0;
  if (!config::read_joint_count(path, count, err)) {
    std::fprintf(stderr, "boomrt: %s\n", err.to_string().c_str());
    return config::kConfigExitCode;
  }
  switch (count) {
    case 4: return run.template operator()<4>();
    case 5: return run.template operator()<5>();
    default:
      std::fprintf(stderr,
                   "boomrt: %s: boom.joints: %d joints; this build supports booms of 4 or 5 joints\n",
                   path.c_str(), count);
      return config::kConfigExitCode;
  }
}

}  // namespace boomrt::cli
