#include "boomrt/sim/run_summary.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <utility>

#include "boomrt/sim/controller_mode_name.hpp"
#include "boomrt/sim/json_writer.hpp"
#include "boomrt/sim/truck_eval.hpp"

namespace boomrt::cli {
namespace {

// Counts, each a JSON number, in the order given.
void write_counts(JsonWriter& j, std::initializer_list<std::pair<const char*, std::uint64_t>> counts) {
  for (const auto& [key, n] : counts) j.key(key).value(static_cast<double>(n));
}

// A number, or null where there is none.
void write_optional(JsonWriter& j, const char* key, const std::optional<double>& v) {
  j.key(key);
  v ? j.value(*v) : j.null();
}

template <int N>
void write_run(JsonWriter& j, const ClosedLoop<N>& loop, const RunEnd& end) {
  const Scenario& s = loop.scenario();
  const SimOptions& o = loop.options();
  j.key("scenario").value(s.name);
  j.key("description").value(s.description);
  j.key("controller").value(ecu::to_string(o.controller));
  j.key("config").value(loop.machine().config.path);
  j.key("transport").value(loop.over_socketcan() ? "socketcan" : "in-process");
  j.key("can_interface").value(o.can_interface);
  j.key("rate_hz").value(o.rate_hz);
  j.key("integrator").value(o.dormand_prince ? "dormand-prince-45" : "fixed-step");
  j.key("ecu_timing");
  if (o.ecu_timing) {
    j.begin_object();
    j.key("phase_us").value(o.ecu_timing->phase_us);
    j.key("jitter_us").value(o.ecu_timing->jitter_us);
    j.key("skip_rate").value(o.ecu_timing->skip_rate);
    j.key("seed").value(static_cast<double>(o.ecu_timing->seed));
    j.key("frame_gap_us").value(o.ecu_timing->frame_gap_us);
    j.key("skipped_releases").value(static_cast<double>(loop.skipped_releases()));
    j.end_object();
  } else {
    j.null();
  }
  j.key("duration_s").value(loop.duration_s());
  j.key("simulated_s").value(static_cast<double>(loop.periods_run() - 1) * loop.dt_s());
  j.key("interrupted").value(end.interrupted);
  j.key("wall_time_s").value(end.wall_s);
}

template <int N>
void write_payload(JsonWriter& j, const ClosedLoop<N>& loop, const RunStatistics<N>& stats) {
  const LoadedMachine<N>& m = loop.machine();
  const sim::EcuTelemetry& tel = loop.telemetry();
  // Truth and belief: the plant's payload, the machine file's, and the ECU's estimate
  // as PayloadEstimate reported it (final; worst error over the last second).
  j.key("payload_true_kg").value(loop.plant_model().payload.mass_kg);
  j.key("payload_nominal_kg").value(m.model.payload.mass_kg);
  j.key("payload_rated_kg").value(m.config.control.executive.payload.rated_kg);
  j.key("payload_estimation").value(m.config.control.executive.payload.estimate);
  const auto& pe = tel.payload_estimate;
  j.key("payload_estimate_kg");
  pe.has ? j.value(pe.value.mass_kg) : j.null();
  j.key("payload_estimate_sigma_kg");
  pe.has ? j.value(pe.value.mass_sigma_kg) : j.null();
  j.key("payload_estimate_valid").value(pe.has && pe.value.valid);
  j.key("payload_believed_kg");
  pe.has ? j.value(pe.value.believed_mass_kg) : j.null();
  j.key("payload_overload").value(pe.has && pe.value.overload);
  const double last_t = static_cast<double>(loop.periods_run() - 1) * loop.dt_s();
  const double worst_error = stats.worst_payload_error_kg(last_t - 1.0 - 1e-9, loop.plant_model().payload.mass_kg);
  j.key("payload_estimate_error_kg");
  worst_error >= 0 ? j.value(worst_error) : j.null();
}

// The boom held at its final pose: the centre-of-pressure margin against the truck's
// true attitude (slope + lean), and what a level-ground assumption would make of it.
template <int N>
void write_held_margin(JsonWriter& j, const ClosedLoop<N>& loop) {
  const Scenario& s = loop.scenario();
  const sim::PlantSample<N>& p = loop.sample();
  Data<double, N> d;
  const double lean_roll = s.slope_roll_rad + p.truck.roll_rad;
  const double lean_pitch = s.slope_pitch_rad + p.truck.pitch_rad;
  const Vec3<double> g_true = truck::gravity_in_truck(loop.truck().gravity_mps2, lean_roll, lean_pitch);
  const Vec3<double> g_level = truck::gravity_in_truck(loop.truck().gravity_mps2, p.truck.roll_rad, p.truck.pitch_rad);
  const double m_true =
      truck::applied_cop_margin(loop.truck(), truck::held_boom_cg_wrench(loop.plant_model(), d, p.q, g_true), g_true);
  const double m_level =
      truck::applied_cop_margin(loop.truck(), truck::held_boom_cg_wrench(loop.plant_model(), d, p.q, g_level), g_level);
  j.key("final_held_margin_m").value(m_true);
  j.key("final_held_margin_level_ground_m").value(m_level);
  j.key("margin_overstated_by_level_ground_m").value(m_level - m_true);
}

// The step response, the stability minima and how the ECU ended.
template <int N>
void write_response(JsonWriter& j, const ClosedLoop<N>& loop, const RunStatistics<N>& stats) {
  using Vec = VecN<double, N>;
  const sim::PlantSample<N>& p = loop.sample();
  const sim::EcuTelemetry& tel = loop.telemetry();
  j.key("start_q").numbers(loop.scenario().start_q);
  const Vec target = stats.meter().has_set_point() ? stats.meter().target() : p.q;
  j.key("setpoint").numbers(target);
  j.key("final_q").numbers(p.q);
  j.key("steady_state_error").numbers(stats.meter().steady_state_error());
  const std::optional<double> ts = stats.meter().settling_time_s();
  write_optional(j, "settling_time_s", ts);
  j.key("settling_band").numbers(stats.meter().band());
  j.key("max_overshoot").numbers(stats.meter().overshoot());
  j.key("max_overshoot_percent").numbers(stats.meter().overshoot_percent());
  write_wrench(j, "final_cg_wrench", p.cg_wrench);
  write_wrench(j, "final_mount_wrench", p.mount_wrench);
  j.key("final_wheel_loads").numbers(p.wheel_loads.load_N);
  j.key("min_cop_margin_m").value(stats.min_cop_margin_m());
  j.key("min_load_ratio").value(stats.min_load_ratio());
  j.key("wheel_lifted").value(stats.any_lifted());
  j.key("tip_over").value(stats.tipped());
  j.key("min_force_angle_Nrad").value(stats.min_force_angle_Nrad());
  j.key("min_applied_force_angle_Nrad").value(stats.min_applied_force_angle_Nrad());
  j.key("applied_tip_over_periods").value(static_cast<double>(stats.applied_tip_over_periods()));
  write_held_margin(j, loop);
  j.key("ecu_final_mode").value(tel.controller_status.has ? controller_mode_name(tel.controller_status.value.mode)
                                                          : "silent");
  j.key("ecu_fault_code").value(tel.controller_status.has ? int(tel.controller_status.value.fault_code) : 0);
  j.key("set_points_sent").value(static_cast<double>(loop.set_points_sent()));
  // How far the boom left the operator's path while the ECU reported RUN, and how far
  // it ended from the set point (the judge's view of "driven wrongly while running").
  j.key("max_path_deviation_while_running").value(stats.max_path_deviation());
  double end_error = 0;
  for (int i = 0; i < N; ++i) end_error = std::fmax(end_error, std::fabs(p.q[i] - target[i]));
  j.key("final_set_point_error").value(end_error);
  j.key("effort_periods").value(static_cast<double>(stats.effort_periods()));
}

template <int N>
void write_attitude(JsonWriter& j, const ClosedLoop<N>& loop) {
  const ecu::EcuNode<double, N>* ecu = loop.ecu();
  // Chassis attitude at the end (ISO 8855): the plant's truth (slope + lean) and what
  // the ECU took from its tilt sensor (lockstep only; null over SocketCAN and on a
  // truck without the sensor).
  const sim::ChassisAttitude truth = loop.true_attitude();
  j.key("attitude_true_rad").begin_object();
  j.key("roll").value(truth.roll_rad);
  j.key("pitch").value(truth.pitch_rad);
  j.end_object();
  j.key("attitude_estimate_rad");
  if (ecu && loop.tilt_setup().present) {
    j.begin_object();
    j.key("roll").value(ecu->input().chassis_roll_rad);
    j.key("pitch").value(ecu->input().chassis_pitch_rad);
    j.key("valid").value(ecu->input().attitude_valid);
    j.end_object();
  } else {
    j.null();
  }
}

// The simulated sensors as configured, and what the tilt sensor sent.
template <int N>
void write_sensors(JsonWriter& j, const ClosedLoop<N>& loop) {
  const auto per_joint = [&](const char* key, const std::array<double, N>& v) {
    j.key(key).begin_array();
    for (const double x : v) j.value(x);
    j.end_array();
  };
  const sim::SensorConfig<N>& psc = loop.position_sensors();
  j.key("position_sensors").begin_object();
  per_joint("quantum", psc.quantum);
  per_joint("noise_std", psc.noise_std);
  j.key("latency_s").value(psc.latency_periods * loop.dt_s());
  j.end_object();
  const sim::EffortSensorConfig<N>& esc = loop.effort_sensors();
  j.key("effort_sensors").begin_object();
  per_joint("noise_std", esc.noise_std);
  per_joint("bias", esc.bias);
  per_joint("quantum", esc.quantum);
  per_joint("full_scale", esc.full_scale);
  j.key("seed").value(static_cast<double>(esc.seed));
  j.end_object();
  const sim::TiltSensorCounters& tsc = loop.tilt_sensor().counters();
  j.key("tilt_sensor").begin_object();
  j.key("present").value(loop.tilt_setup().present);
  write_counts(j, {{"frames_sent", tsc.frames_sent}, {"silenced_slots", tsc.silenced_slots},
                   {"faulted_frames", tsc.faulted_frames}});
  j.key("noise_std_rad").value(loop.tilt_sensor().config().noise_std_rad);
  j.key("latency_s").value(loop.tilt_sensor().latency_s());
  j.end_object();
}

// The lockstep ECU's counters and mode transitions (absent over SocketCAN).
template <int N>
void write_ecu_counters(JsonWriter& j, const ClosedLoop<N>& loop) {
  const ecu::EcuNode<double, N>* ecu = loop.ecu();
  if (ecu) {
    const auto& c = ecu->output().counters;
    j.key("ecu_counters").begin_object();
    write_counts(j, {{"ticks", c.ticks}, {"set_points_accepted", c.set_points_accepted},
                     {"set_points_refused", c.set_points_refused}, {"envelope_limited_ticks", c.envelope_limited_ticks},
                     {"truck_rejected_steps", c.truck_rejected_steps}, {"moves_resumed", c.moves_resumed}});
    const control::EstimatorCounters& ec = ecu->executive().estimator_counters();
    write_counts(j, {{"estimator_accepted", ec.samples_accepted}, {"estimator_missed", ec.samples_missed},
                     {"estimator_rejected_jump", ec.rejected_jump}, {"estimator_reacquired", ec.reacquired}});
    const control::PayloadCounters& pc = ecu->executive().payload_counters();
    write_counts(j, {{"payload_updates", pc.updates}, {"payload_skipped_motion", pc.skipped_motion},
                     {"payload_restarts", pc.restarts}, {"overload_ticks", c.overload_ticks},
                     {"overload_refused_set_points", c.overload_refused_set_points}});
    const control::FaultCounters& fc = ecu->executive().fault_monitor().counters();
    write_counts(j, {{"holds", fc.holds}, {"recoveries", fc.recoveries}, {"faults", fc.faults},
                     {"attitude_holds", fc.attitude_holds}});
    const ecu::EcuNodeCounters& nc = ecu->counters();
    const can::TiltCounters& tc = ecu->tilt_sensor().counters();
    write_counts(j, {{"tilt_frames", nc.tilt_frames}, {"tilt_frames_accepted", nc.tilt_frames_accepted},
                     {"tilt_frames_rejected", nc.tilt_frames_rejected}, {"tilt_frames_ignored", nc.tilt_frames_ignored},
                     {"tilt_invalid", tc.bad_dlc + tc.sensor_error + tc.not_available + tc.out_of_range},
                     {"tilt_not_fully_functional", tc.not_fully_functional},
                     {"tilt_implausible_range", tc.implausible_range}, {"tilt_implausible_rate", tc.implausible_rate},
                     {"tilt_timeout_events", tc.timeout_events},
                     {"attitude_invalid_ticks", nc.attitude_invalid_ticks}});
    j.key("transitions").begin_array();
    const auto& log = ecu->transitions();
    for (std::size_t k = 0; k < log.size(); ++k) {
      const auto& e = log.at(k);
      j.begin_object();
      j.key("t_s").value(static_cast<double>(e.time_us - loop.t0_us()) * 1e-6);
      j.key("from").value(control::to_string(e.from));
      j.key("to").value(control::to_string(e.to));
      j.key("cause").value(static_cast<double>(static_cast<int>(e.cause)));
      j.end_object();
    }
    j.end_array();
    j.end_object();
  }
}

template <int N>
void write_boom_node(JsonWriter& j, const ClosedLoop<N>& loop) {
  const sim::BoomNodeCounters& bc = loop.boom_counters();
  j.key("boom_node").begin_object();
  write_counts(j, {{"position_samples_sent", bc.position_samples_sent}, {"command_samples", bc.command_samples},
                   {"command_timeouts", bc.command_timeouts}, {"command_timeout_periods", bc.command_timeout_periods},
                   {"command_foreign_source", bc.command_foreign_source}, {"flood_frames_sent", bc.flood_frames_sent}});
  j.end_object();
}

void write_fault_reactions(JsonWriter& j, const std::vector<FaultReaction>& reactions) {
  j.key("faults").begin_array();
  for (const FaultReaction& r : reactions) {
    j.begin_object();
    j.key("kind").value(r.kind);
    j.key("start_s").value(r.start_s);
    j.key("end_s").value(r.end_s);
    write_optional(j, "detected_after_ms", r.detected_after_ms);
    j.key("reaction").value(r.reaction);
    write_optional(j, "recovered_at_s", r.recovered_at_s);
    j.key("driven_while_not_running_periods").value(static_cast<double>(r.driven_while_not_running));
    j.end_object();
  }
  j.end_array();
}

// The tip and rebalance requests (only when the scenario has them): each one's target,
// what its last TipStatus said and where the plant's joints took the tip.
template <int N>
void write_tip_requests(JsonWriter& j, const ClosedLoop<N>& loop, const RunStatistics<N>& stats) {
  if (stats.tip_requests().empty()) {
    bool any = false;
    for (const ScenarioSetPoint& p : loop.scenario().set_points) any = any || p.is_tip();
    if (!any) return;
  }
  j.key("tip").begin_object();
  j.key("tip_set_points_sent").value(static_cast<double>(loop.tip_set_points_sent()));
  j.key("min_load_ratio").value(stats.min_load_ratio());
  j.key("requests").begin_array();
  for (const TipRequestStats& r : stats.tip_requests()) {
    const bool rebalance = r.kind == SetPointKind::kRebalance;
    j.begin_object();
    j.key("entry").value(static_cast<int>(r.entry));
    j.key("mode").value(to_string(r.kind));
    j.key("time_s").value(r.time_s);
    j.key("sequence").value(static_cast<int>(r.sequence));
    j.key("target").numbers(r.target_m);
    const std::optional<can::TipStatus<double>>& st = r.status;
    j.key("state").value(st ? can::to_string(st->state) : "none");
    j.key("refusal").value(st ? can::to_string(st->refusal) : "none");
    j.key("path").value(st ? can::to_string(st->path) : "none");
    write_optional(j, "min_load_ratio", st ? std::optional<double>(st->min_load_ratio) : std::nullopt);
    write_optional(j, "naive_min_load_ratio", st ? std::optional<double>(st->naive_min_load_ratio) : std::nullopt);
    write_optional(j, "cop_margin_m", st ? std::optional<double>(st->cop_margin_m) : std::nullopt);
    write_optional(j, "path_min_margin_m", st ? std::optional<double>(st->path_min_margin_m) : std::nullopt);
    j.key("reached_tip").numbers(r.end_tip_m);
    j.key("tip_error_m").value((r.end_tip_m - r.target_m).norm());
    write_optional(j, "max_tip_deviation_m", rebalance ? std::optional<double>(r.max_deviation_m) : std::nullopt);
    j.key("start_min_load_ratio").value(r.start_min_load_ratio);
    j.key("end_min_load_ratio").value(r.end_min_load_ratio);
    j.end_object();
  }
  j.end_array();
  j.end_object();
}

// Where the other files are, and what became of them.
void write_files(JsonWriter& j, const SimOptions& o, const RunEnd& end) {
  j.key("csv").value("run.csv");
  j.key("csv_rows").value(static_cast<double>(end.csv_rows));
  if (!o.candump_path.empty()) {
    j.key("candump").begin_object();
    j.key("file").value(o.candump_path);
    j.key("frames").value(static_cast<double>(end.captured_frames));
    j.end_object();
  } else {
    j.key("candump").null();
  }
  j.key("plots_error").value(end.plot_error);
}

}  // namespace

template <int N>
bool run_summary_json(const ClosedLoop<N>& loop, const RunStatistics<N>& stats, const RunEnd& end, std::string& out,
                      std::string& error) {
  JsonWriter j;
  j.begin_object();
  write_run(j, loop, end);
  write_payload(j, loop, stats);
  write_response(j, loop, stats);
  write_attitude(j, loop);
  write_sensors(j, loop);
  write_ecu_counters(j, loop);
  write_boom_node(j, loop);
  write_fault_reactions(j, stats.reactions());
  write_tip_requests(j, loop, stats);
  write_files(j, loop.options(), end);
  j.end_object();
  if (!j.finish(out, error)) return false;
  out += '\n';
  return true;
}

template bool run_summary_json<4>(const ClosedLoop<4>&, const RunStatistics<4>&, const RunEnd&, std::string&,
                                  std::string&);
template bool run_summary_json<5>(const ClosedLoop<5>&, const RunStatistics<5>&, const RunEnd&, std::string&,
                                  std::string&);

}  // namespace boomrt::cli
