#pragma once
// Loads a machine description (config/*.toml, schema in DESIGN.md section 3) into the
// core's parameter structs. Every value is checked; the first problem is reported as
// a ConfigError with file, line and key path. Unknown keys are errors too, so a typo
// never falls back to a default unnoticed.
#include <array>
#include <string>

#include "boomrt/config/config_error.hpp"
#include "boomrt/core/model.hpp"
#include "boomrt/truck/params.hpp"
#include "boomrt/truck/stability.hpp"

namespace boomrt::config {

template <int N>
struct ControlSection {
  std::array<double, N> kp{};
  std::array<double, N> kd{};
};

template <int N>
struct MachineConfig {
  std::string path;
  ModelParams<double, N> boom{};
  std::array<std::string, N> joint_names{};
  truck::TruckParams<double> truck{};            // [truck], [truck.front], [truck.rear]
  truck::StabilityThresholds<double> stability{};  // [truck.stability] (optional)
  ControlSection<N> control{};
};

// Number of [[boom.joints]] tables in the file (to choose the compiled N).
// Returns false and fills err when the file cannot be read or has no joints.
bool read_joint_count(const std::string& path, int& count, ConfigError& err);

// Loads and validates the whole file for a boom of exactly N joints.
template <int N>
bool load_machine(const std::string& path, MachineConfig<N>& out, ConfigError& err);

// Builds the core model from a loaded config (already validated by load_machine).
template <int N>
bool build_model_from(const MachineConfig<N>& cfg, Model<double, N>& model, ConfigError& err);

}  // namespace boomrt::config
