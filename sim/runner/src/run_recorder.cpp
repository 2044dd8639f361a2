#include "boomrt/sim/run_recorder.hpp"

#include <cmath>

namespace boomrt::cli {

template <int N>
bool RunRecorder<N>::open(const ClosedLoop<N>& loop, std::string& error) {
  const SimOptions& o = loop.options();
  // In lockstep the bus shows the capture every frame on the wire; over SocketCAN
  // the loop records what this process sends and receives.
  if (!o.candump_path.empty()) {
    if (!candump_.open(o.candump_path, o.can_interface.empty() ? "can0" : o.can_interface)) {
      error = "cannot write " + o.candump_path + ".tmp (--candump)";
      return false;
    }
    capturing_ = true;
  }
  add_columns(loop.machine());
  if (!log_.open(o.out_dir + "/run.csv")) {
    error = "cannot write " + o.out_dir + "/run.csv";
    return false;
  }
  return true;
}

template <int N>
bool RunRecorder<N>::finish_capture() {
  if (!capturing_) return true;
  capturing_ = false;
  return candump_.finish();
}

template <int N>
void RunRecorder<N>::add_columns(const LoadedMachine<N>& machine) {
  const auto& names = machine.config.joint_names;
  auto unit = [&](std::size_t i, const char* rev, const char* pri) {
    return machine.model.type[i] == JointType::kPrismatic ? pri : rev;
  };
  col_.t = log_.add("t_s");
  const struct {
    int* col;
    const char* prefix;
    const char* rev;
    const char* pri;
  } per_joint[] = {{&col_.q, "q_", "_rad", "_m"},
                   {&col_.qd, "qd_", "_radps", "_mps"},
                   {&col_.q_ref, "qref_", "_rad", "_m"},
                   {&col_.q_est, "qest_", "_rad", "_m"},
                   {&col_.qd_est, "qdest_", "_radps", "_mps"},
                   {&col_.effort_cmd, "effort_cmd_", "_Nm", "_N"},
                   {&col_.effort, "effort_", "_Nm", "_N"}};
  for (const auto& pj : per_joint) {
    for (std::size_t i = 0; i < static_cast<std::size_t>(N); ++i) {
      const int c = log_.add(pj.prefix + names[i] + unit(i, pj.rev, pj.pri));
      if (i == 0) *pj.col = c;
    }
  }
  for (const char* w : {"mount", "cg"}) {
    int first = -1;
    for (const char* part : {"_fx_N", "_fy_N", "_fz_N", "_mx_Nm", "_my_Nm", "_mz_Nm"}) {
      const int c = log_.add(std::string(w) + part);
      if (first < 0) first = c;
    }
    (w[0] == 'm' ? col_.mount : col_.cg) = first;
  }
  col_.loads = log_.add("load_fl_N");
  log_.add("load_fr_N");
  log_.add("load_rl_N");
  log_.add("load_rr_N");
  col_.lifted = log_.add("lifted_fl");
  log_.add("lifted_fr");
  log_.add("lifted_rl");
  log_.add("lifted_rr");
  col_.min_load_ratio = log_.add("min_load_ratio");
  col_.cop_margin = log_.add("cop_margin_m");
  col_.force_angle = log_.add("force_angle_Nrad");
  col_.tip_over = log_.add("tip_over");
  // The rigid-truck force angle of the wrench alone: what would tip if it were held.
  col_.applied_force_angle = log_.add("applied_force_angle_Nrad");
  col_.applied_tip_over = log_.add("applied_tip_over");
  col_.mode = log_.add("command_mode");     // what the actuators did: 0 disabled, 1 effort, 2 hold
  col_.ecu_mode = log_.add("ecu_mode");     // ControllerStatus mode: 0 init, 2 run, 3 hold, 5 fault
  col_.fault_code = log_.add("fault_code");
  col_.envelope_scale = log_.add("envelope_scale");
  col_.envelope_reason = log_.add("envelope_reason");
  col_.ecu_margin = log_.add("ecu_margin_m");                  // EnvelopeStatus: the ECU's CoP margin now
  col_.ecu_margin_predicted = log_.add("ecu_margin_predicted_m");  // and at the predicted pose
  col_.payload_true = log_.add("payload_true_kg");            // the plant's payload
  col_.payload_estimate = log_.add("payload_estimate_kg");    // PayloadEstimate: the ECU's estimate
  col_.payload_believed = log_.add("payload_believed_kg");    // and the payload its models use
  // Chassis attitude (ISO 8855): the plant's true slope + lean, and what the ECU uses
  // (its tilt sensor's last accepted reading; lockstep only).
  col_.attitude_true = log_.add("roll_true_rad");
  log_.add("pitch_true_rad");
  col_.attitude_est = log_.add("roll_est_rad");
  log_.add("pitch_est_rad");
  // The bucket tip the plant's joints reach (truck axes), and the TipStatus the
  // operator last received: state, refusal and path as their wire codes.
  col_.tip = log_.add("tip_x_m");
  log_.add("tip_y_m");
  log_.add("tip_z_m");
  col_.tip_state = log_.add("tip_state");      // -1 none yet, 0 idle .. 5 refused
  col_.tip_refusal = log_.add("tip_refusal");  // 0 none .. 10 overload
  col_.tip_path = log_.add("tip_path");        // 0 none .. 4 along-family
}

template <int N>
void RunRecorder<N>::row(double t_s, const sim::ActuatorCommand<N>& cmd, const ClosedLoop<N>& loop,
                         const Vec3<double>& tip_m) {
  const sim::PlantSample<N>& p = loop.sample();
  const ecu::EcuNode<double, N>* ecu = loop.ecu();
  log_.set(col_.t, t_s);
  for (int i = 0; i < N; ++i) {
    log_.set(col_.q + i, p.q[i]);
    log_.set(col_.qd + i, p.qd[i]);
    // The ECU's reference: known here only in lockstep (not sent on the bus).
    log_.set(col_.q_ref + i, ecu ? ecu->output().reference.q[i] : std::nan(""));
    // And its estimate of the joint state (lockstep only, like the reference).
    log_.set(col_.q_est + i, ecu ? ecu->output().estimate.q[i] : std::nan(""));
    log_.set(col_.qd_est + i, ecu ? ecu->output().estimate.qd[i] : std::nan(""));
    log_.set(col_.effort_cmd + i, cmd.effort_Nm_or_N[static_cast<std::size_t>(i)]);
    log_.set(col_.effort + i, p.effort_applied[i]);
  }
  for (int k = 0; k < 3; ++k) {
    log_.set(col_.mount + k, p.mount_wrench.force_N[k]);
    log_.set(col_.mount + 3 + k, p.mount_wrench.moment_Nm[k]);
    log_.set(col_.cg + k, p.cg_wrench.force_N[k]);
    log_.set(col_.cg + 3 + k, p.cg_wrench.moment_Nm[k]);
  }
  for (int c = 0; c < 4; ++c) {
    log_.set(col_.loads + c, p.wheel_loads.load_N[static_cast<std::size_t>(c)]);
    log_.set(col_.lifted + c, p.wheel_loads.lifted[static_cast<std::size_t>(c)] ? 1 : 0);
  }
  log_.set(col_.min_load_ratio, p.stability.min_load_ratio);
  log_.set(col_.cop_margin, p.stability.cop_margin_m);
  log_.set(col_.force_angle, p.stability.force_angle_Nrad);
  log_.set(col_.tip_over, p.stability.tip_over ? 1 : 0);
  log_.set(col_.applied_force_angle, p.stability.applied_force_angle_Nrad);
  log_.set(col_.applied_tip_over, p.stability.applied_tip_over ? 1 : 0);
  log_.set(col_.mode, static_cast<double>(static_cast<int>(cmd.mode)));
  const sim::EcuTelemetry& tel = loop.telemetry();
  log_.set(col_.ecu_mode, tel.controller_status.has ? static_cast<double>(static_cast<int>(tel.controller_status.value.mode)) : -1);
  log_.set(col_.fault_code, tel.controller_status.has ? tel.controller_status.value.fault_code : 0);
  log_.set(col_.envelope_scale, tel.envelope_status.has ? tel.envelope_status.value.velocity_scale : 1.0);
  log_.set(col_.envelope_reason, tel.envelope_status.has ? static_cast<double>(static_cast<int>(tel.envelope_status.value.reason)) : 0);
  log_.set(col_.ecu_margin, tel.envelope_status.has ? tel.envelope_status.value.margin_m : std::nan(""));
  log_.set(col_.ecu_margin_predicted,
           tel.envelope_status.has ? tel.envelope_status.value.margin_predicted_m : std::nan(""));
  log_.set(col_.payload_true, loop.plant_model().payload.mass_kg);
  log_.set(col_.payload_estimate, tel.payload_estimate.has ? tel.payload_estimate.value.mass_kg : std::nan(""));
  log_.set(col_.payload_believed,
           tel.payload_estimate.has ? tel.payload_estimate.value.believed_mass_kg : std::nan(""));
  const sim::ChassisAttitude truth = loop.true_attitude();
  log_.set(col_.attitude_true, truth.roll_rad);
  log_.set(col_.attitude_true + 1, truth.pitch_rad);
  const bool estimated = ecu && loop.tilt_setup().present;
  log_.set(col_.attitude_est, estimated ? ecu->input().chassis_roll_rad : std::nan(""));
  log_.set(col_.attitude_est + 1, estimated ? ecu->input().chassis_pitch_rad : std::nan(""));
  for (int k = 0; k < 3; ++k) log_.set(col_.tip + k, tip_m[k]);
  const auto& ts = tel.tip_status;
  log_.set(col_.tip_state, ts.has ? static_cast<double>(static_cast<int>(ts.value.state)) : -1);
  log_.set(col_.tip_refusal, ts.has ? static_cast<double>(static_cast<int>(ts.value.refusal)) : 0);
  log_.set(col_.tip_path, ts.has ? static_cast<double>(static_cast<int>(ts.value.path)) : 0);
  log_.write_row();
}

template class RunRecorder<4>;
template class RunRecorder<5>;

}  // namespace boomrt::cli
