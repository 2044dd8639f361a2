#include "boomrt/machine_file/executive_config.hpp"

#include <cmath>

#include "boomrt/can/joint_efforts.hpp"

namespace boomrt::config {

template <int N>
ecu::ExecutiveConfig<double, N> executive_config_from(const MachineConfig<N>& machine, const Model<double, N>& boom,
                                                      double dt_s) {
  const ControlSection<N>& c = machine.control;
  // Joint limits and the joint-type rate limits first; the file's values on top.
  ecu::ExecutiveConfig<double, N> e = ecu::executive_config_for(boom, c.kp, c.kd);
  e.dt_s = dt_s;
  e.controller = c.law;
  e.computed_torque = control::ComputedTorqueGains<double, N>::critically_damped(c.ct_natural_frequency);
  e.compensate_truck_lean = c.compensate_truck_lean;
  for (int i = 0; i < N; ++i) {
    const auto k = static_cast<std::size_t>(i);
    e.effort_max[i] = c.effort_max[k];
    e.estimator.bandwidth_hz[i] = c.estimator_bandwidth[k];
    e.estimator.max_step[i] = c.estimator_max_step[k];
    if (c.qd_max[k] > 0) e.reference.qd_max[i] = c.qd_max[k];
    if (c.qdd_max[k] > 0) e.reference.qdd_max[i] = c.qdd_max[k];
  }
  e.envelope.warning_margin = c.warning_margin;
  e.envelope.limit_margin = c.limit_margin;
  e.envelope_lookahead_s = c.lookahead;
  // Every threshold the file states in seconds becomes ticks of this period here, so
  // the loop rate changes no reaction time.
  control::apply_reaction_times(c.reaction, dt_s, e.fault, e.estimator);
  for (int i = 0; i < N; ++i) e.supervision.tracking_error_max[i] = c.tracking_error_max[static_cast<std::size_t>(i)];
  e.supervision.tracking_time_s = c.tracking_time;
  e.supervision.saturation_time_s = c.saturation_time;
  e.fault.supervision_hold_ticks = control::ticks_covering(c.supervision_hold_time, dt_s);
  // [sensors.tilt] hold_after [s]: the attitude invalid this long in RUN -> HOLD.
  e.fault.attitude_stale_after_ticks = control::ticks_covering(machine.tilt.hold_after_s, dt_s);
  e.stability = machine.stability;

  // Payload: the estimator takes one sample per JointEfforts period; times in the
  // file become per-sample counts here.
  const double sample_s = static_cast<double>(can::kJointEffortsPeriod_us) * 1e-6;
  e.payload.estimate = c.payload_estimate;
  e.payload.hold_until_weighed = c.payload_hold_until_weighed;
  e.payload_sample_s = sample_s;
  e.payload.rated_kg = c.payload_rated_kg;
  e.payload.overload_factor = c.payload_overload_factor;
  control::PayloadEstimatorConfig<double, N>& p = e.payload_estimator;
  p.forgetting = std::exp(-sample_s / c.payload_memory);
  // The effective sample count saturates at 1 / (1 - lambda), about memory / sample_s.
  p.min_effective_updates = c.payload_min_data_time / sample_s;
  p.estimate_offset_x = c.payload_estimate_offset;
  p.nominal_offset_m = machine.boom.payload.offset_m;
  p.prior_mass_kg = machine.boom.payload.mass_kg;
  for (int i = 0; i < N; ++i) {
    const auto k = static_cast<std::size_t>(i);
    p.effort_sigma[i] = c.payload_effort_sigma[k] > 0 ? c.payload_effort_sigma[k] : 0.0035 * c.effort_max[k];
    p.qd_max[i] = c.payload_rest_qd_max[k];
    p.qdd_max[i] = c.payload_rest_qdd_max[k];
  }
  return e;
}

template ecu::ExecutiveConfig<double, 4> executive_config_from<4>(const MachineConfig<4>&, const Model<double, 4>&,
                                                                  double);
template ecu::ExecutiveConfig<double, 5> executive_config_from<5>(const MachineConfig<5>&, const Model<double, 5>&,
                                                                  double);

}  // namespace boomrt::config
