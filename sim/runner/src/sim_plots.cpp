#include "boomrt/sim/sim_plots.hpp"

namespace boomrt::cli {

template <int N>
std::vector<PlotSpec> sim_plot_specs(const LoadedMachine<N>& machine) {
  std::vector<PlotSpec> plots;
  const auto& names = machine.config.joint_names;
  PlotSpec angles{"joint_angles.png", "joint angles", "angle [deg]", {}, false};
  PlotSpec ext{"joint_extension.png", "prismatic joints", "extension [m]", {}, false};
  PlotSpec torques{"joint_torques.png", "applied joint torques / forces", "torque [N m] / force [N]", {}, false};
  for (std::size_t i = 0; i < static_cast<std::size_t>(N); ++i) {
    const bool pri = machine.model.type[i] == JointType::kPrismatic;
    const std::string col = "q_" + names[i] + (pri ? "_m" : "_rad");
    (pri ? ext : angles).series.push_back({col, names[i], pri ? 1.0 : 180.0 / 3.14159265358979323846});
    torques.series.push_back({"effort_" + names[i] + (pri ? "_N" : "_Nm"), names[i] + (pri ? " [N]" : " [N m]"), 1.0});
  }
  plots.push_back(angles);
  if (!ext.series.empty()) plots.push_back(ext);
  plots.push_back(torques);
  plots.push_back({"base_moments.png", "moments of the boom on the truck at the mount", "moment [N m]",
                   {{"mount_mx_Nm", "Mx", 1}, {"mount_my_Nm", "My", 1}, {"mount_mz_Nm", "Mz", 1}}, false});
  plots.push_back({"base_forces.png", "forces of the boom on the truck at the mount", "force [N]",
                   {{"mount_fx_N", "Fx", 1}, {"mount_fy_N", "Fy", 1}, {"mount_fz_N", "Fz", 1}}, false});
  plots.push_back({"wheel_loads.png", "wheel normal loads", "load [N]",
                   {{"load_fl_N", "front left", 1}, {"load_fr_N", "front right", 1}, {"load_rl_N", "rear left", 1},
                    {"load_rr_N", "rear right", 1}},
                   false});
  plots.push_back({"stability.png", "stability margins and envelope", "margin [m] / ratio / scale",
                   {{"cop_margin_m", "CoP margin [m]", 1}, {"min_load_ratio", "min wheel-load ratio", 1},
                    {"envelope_scale", "envelope velocity scale", 1}},
                   false});
  return plots;
}

template std::vector<PlotSpec> sim_plot_specs<4>(const LoadedMachine<4>&);
template std::vector<PlotSpec> sim_plot_specs<5>(const LoadedMachine<5>&);

}  // namespace boomrt::cli
