#pragma once
// The tip-shape search's configuration (truck::TipShapeConfig) from a loaded machine
// file: the CoP margin it prefers is the envelope's warning margin from
// [control.envelope]; the platform pitch to hold and the boom's clearance above the
// ground are the request's (the machine file states neither). `boomrt tip`,
// `boomrt envelope --morph` and boomrt-callcount configure the search through it.
#include "boomrt/machine_file/machine_config.hpp"
#include "boomrt/truck/stable_tip_shape.hpp"

namespace boomrt::config {

// platform_rad: the pitch to hold (0: level); clearance_m: the lowest point of the
// boom's centre line above the ground (the core's default, 0.3 m, unless given).
template <int N>
truck::TipShapeConfig<double> tip_shape_config_from(const MachineConfig<N>& machine, double platform_rad = 0.0,
                                                    double clearance_m = truck::TipShapeConfig<double>{}.clearance_m);

}  // namespace boomrt::config
