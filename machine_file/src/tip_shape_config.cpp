#include "boomrt/machine_file/tip_shape_config.hpp"

namespace boomrt::config {

template <int N>
truck::TipShapeConfig<double> tip_shape_config_from(const MachineConfig<N>& machine, double platform_rad,
                                                    double clearance_m) {
  truck::TipShapeConfig<double> c;
  c.platform_rad = platform_rad;
  c.clearance_m = clearance_m;
  c.warning_margin_m = machine.control.executive.envelope.warning_margin;
  return c;
}

template truck::TipShapeConfig<double> tip_shape_config_from<4>(const MachineConfig<4>&, double, double);
template truck::TipShapeConfig<double> tip_shape_config_from<5>(const MachineConfig<5>&, double, double);

}  // namespace boomrt::config
