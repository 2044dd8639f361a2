#include "boomrt/machine_file/executive_config.hpp"

#include "boomrt/can/joint_efforts.hpp"

namespace boomrt::config {

template <int N>
ecu::ExecutiveConfig<double, N> executive_config_from(const MachineConfig<N>& machine, const Model<double, N>& boom,
                                                      double dt_s) {
  const ControlSection<N>& c = machine.control;
  // The file's values as the loader read them (the core's defaults where it states
  // none); the joint limits, the gains and everything the period decides on top.
  ecu::ExecutiveConfig<double, N> e = c.executive;
  ecu::apply_joint_limits(boom, e);
  e.dt_s = dt_s;
  for (int i = 0; i < N; ++i) {
    const auto k = static_cast<std::size_t>(i);
    e.pd.kp[i] = c.kp[k];
    e.pd.kd[i] = c.kd[k];
  }
  e.computed_torque = control::ComputedTorqueGains<double, N>::critically_damped(c.ct_natural_frequency);
  // Every threshold the file states in seconds becomes ticks of this period here, so
  // the loop rate changes no reaction time.
  control::apply_reaction_times(c.reaction, dt_s, e.fault, e.estimator);
  // [sensors.tilt] hold_after [s]: the attitude invalid this long in RUN -> HOLD.
  e.fault.attitude_stale_after_ticks = control::ticks_covering(machine.tilt.hold_after_s, dt_s);
  e.stability = machine.stability;

  // Payload: the estimator takes one sample per JointEfforts period; times in the
  // file become per-sample counts here.
  const double sample_s = static_cast<double>(can::kJointEffortsPeriod_us) * 1e-6;
  e.payload_sample_s = sample_s;
  control::PayloadEstimatorConfig<double, N>& p = e.payload_estimator;
  control::apply_payload_times(c.payload_times, sample_s, p);
  p.nominal_offset_m = machine.boom.payload.offset_m;
  p.prior_mass_kg = machine.boom.payload.mass_kg;
  for (int i = 0; i < N; ++i) {
    const auto k = static_cast<std::size_t>(i);
    p.effort_sigma[i] = c.payload_effort_sigma[k] > 0 ? c.payload_effort_sigma[k] : 0.0035 * e.effort_max[i];
  }
  return e;
}

template ecu::ExecutiveConfig<double, 4> executive_config_from<4>(const MachineConfig<4>&, const Model<double, 4>&,
                                                                  double);
template ecu::ExecutiveConfig<double, 5> executive_config_from<5>(const MachineConfig<5>&, const Model<double, 5>&,
                                                                  double);

}  // namespace boomrt::config
