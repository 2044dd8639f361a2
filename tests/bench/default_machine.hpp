#pragma once
// The default 5-joint machine (config/f450_boom.toml) for the ECU benchmarks: the
// file, the boom model and the truck built from it. Aborts on a broken machine file
// (a benchmark set-up, not a test).
#include <cstdio>
#include <cstdlib>
#include <string>

#include "boomrt/machine_file/machine_config.hpp"
#include "boomrt/truck/build_truck.hpp"

namespace boomrt::bench {

inline void load_default_machine(config::MachineConfig<5>& cfg, Model<double, 5>& model,
                                 truck::TruckModel<double>& truck, const char* who) {
  config::ConfigError err;
  const std::string path = std::string(BOOMRT_SOURCE_DIR) + "/config/f450_boom.toml";
  truck::TruckField field = truck::TruckField::kNone;
  if (!config::load_machine<5>(path, cfg, err) || !config::build_model_from(cfg, model, err) ||
      truck::build_truck(cfg.truck, truck, &field) != truck::BuildStatus::kOk) {
    std::fprintf(stderr, "%s: %s %s\n", who, err.to_string().c_str(), truck::truck_field_key(field));
    std::abort();
  }
}

}  // namespace boomrt::bench
