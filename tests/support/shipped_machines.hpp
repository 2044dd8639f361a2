#pragma once
// The machines the project ships, as the tests and benchmarks use them:
// config/f450_boom.toml (the default 5-joint machine) and config/paper_4joint.toml,
// read through the machine-file loader, so no test carries a hand copy of them. A file
// that does not load stops the program with the loader's message: every result that
// uses it would be checked against nothing.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "boomrt/dynamics/boom.hpp"
#include "boomrt/machine_file/machine_config.hpp"

namespace boomrt::test {

inline std::string source_path(const std::string& rel) { return std::string(BOOMRT_SOURCE_DIR) + "/" + rel; }

// The machine file at rel (from the source tree's root).
template <int N>
config::MachineConfig<N> shipped_machine(const std::string& rel) {
  config::MachineConfig<N> cfg;
  config::ConfigError err;
  if (!config::load_machine<N>(source_path(rel), cfg, err)) {
    std::fprintf(stderr, "the shipped machine file does not load: %s\n", err.to_string().c_str());
    std::abort();
  }
  return cfg;
}

inline config::MachineConfig<5> default_machine() { return shipped_machine<5>("config/f450_boom.toml"); }
inline config::MachineConfig<4> paper_machine() { return shipped_machine<4>("config/paper_4joint.toml"); }

// The default machine's boom, with its rated payload or another.
inline ModelParams<double, 5> default_boom_params() { return default_machine().boom; }
inline ModelParams<double, 5> default_boom_params(double payload_kg) {
  ModelParams<double, 5> p = default_boom_params();
  p.payload.mass_kg = payload_kg;
  return p;
}

// The paper's 4-joint boom (the default machine without its extension).
inline ModelParams<double, 4> paper_boom_params() { return paper_machine().boom; }

}  // namespace boomrt::test
