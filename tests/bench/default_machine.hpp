#pragma once
// The default 5-joint machine (config/f450_boom.toml, shipped_machines.hpp) for the
// ECU benchmarks: the file, the boom model and the truck built from it. Aborts on a
// broken machine file (a benchmark set-up, not a test).
#include <cstdio>
#include <cstdlib>

#include "boomrt/truck/build_truck.hpp"
#include "shipped_machines.hpp"

namespace boomrt::bench {

inline void load_default_machine(config::MachineConfig<5>& cfg, Model<double, 5>& model,
                                 truck::TruckModel<double>& truck, const char* who) {
  cfg = test::default_machine();
  config::ConfigError err;
  truck::TruckField field = truck::TruckField::kNone;
  if (!config::build_model_from(cfg, model, err) ||
      truck::build_truck(cfg.truck, truck, &field) != truck::BuildStatus::kOk) {
    std::fprintf(stderr, "%s: %s %s\n", who, err.to_string().c_str(), truck::truck_field_key(field));
    std::abort();
  }
}

}  // namespace boomrt::bench
