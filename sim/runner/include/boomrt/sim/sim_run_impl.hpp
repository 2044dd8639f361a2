#pragma once
// SimRun's member functions (sim_run.hpp).
#include <unistd.h>

#include <algorithm>
#include <chrono>

#include "boomrt/machine_file/tilt_sensor_config.hpp"
#include "boomrt/sim/json_writer.hpp"
#include "boomrt/sim/run_plots.hpp"
#include "boomrt/sim/tilt_faults.hpp"
#include "boomrt/sim/truck_eval.hpp"

namespace boomrt::cli {

inline const char* controller_mode_name(can::ControllerMode m) {
  switch (m) {
    case can::ControllerMode::kInit: return "init";
    case can::ControllerMode::kStandby: return "standby";
    case can::ControllerMode::kActive: return "run";
    case can::ControllerMode::kDegraded: return "hold";
    case can::ControllerMode::kSafeStop: return "safe-stop";
    case can::ControllerMode::kFault: return "fault";
  }
  return "?";
}

namespace detail {
// Encoder steps of the simulated boom: 18-bit absolute encoders on the revolute
// joints, 0.1 mm on a telescope's wire sensor.
template <int N>
sim::SensorConfig<N> default_sensors(const Model<double, N>& boom) {
  sim::SensorConfig<N> c;
  for (std::size_t i = 0; i < static_cast<std::size_t>(N); ++i) {
    c.quantum[i] = boom.type[i] == JointType::kPrismatic ? 1e-4 : 6.283185307179586 / 262144.0;
  }
  return c;
}

// Effort sensors of the simulated boom: sim::make_effort_sensor_config's assumed
// 350 bar, 0.25 % FS, 12-bit transducer on every joint, each cylinder (or the slew
// drive) sized to reach the joint's effort_max at 250 bar (joint_sensors.hpp says
// why). A scenario or machine file may later fill EffortSensorConfig itself.
template <int N>
sim::EffortSensorConfig<N> default_effort_sensors(const VecN<double, N>& effort_max) {
  std::array<double, N> gain{};
  for (int i = 0; i < N; ++i) gain[static_cast<std::size_t>(i)] = sim::effort_per_Pa_for(effort_max[i]);
  return sim::make_effort_sensor_config<N>(gain);
}

inline void sleep_until_us(std::uint64_t t_us) {
  timespec ts;
  ts.tv_sec = static_cast<time_t>(t_us / 1000000);
  ts.tv_nsec = static_cast<long>((t_us % 1000000) * 1000);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
  }
}
}  // namespace detail

// The actuators stop following commands that are older than this (load-holding valves close).
constexpr std::uint64_t kCommandTimeout_us = 20'000;

template <int N>
Model<double, N> SimRun<N>::true_boom(const Model<double, N>& machine, const Scenario& s) {
  Model<double, N> m = machine;
  PayloadParams<double> pl = machine.payload;
  if (s.payload_kg) pl.mass_kg = *s.payload_kg;
  if (s.payload_offset_m) pl.offset_m = Vec3<double>((*s.payload_offset_m)[0], (*s.payload_offset_m)[1], (*s.payload_offset_m)[2]);
  set_payload(m, unloaded_last_body(machine), pl);
  return m;
}

template <int N>
bool SimRun<N>::prepare(std::string& error) {
  plant_model_ = true_boom(m_.model, s_);
  const Model<double, N>& boom = plant_model_;
  period_us_ = static_cast<std::uint64_t>(std::llround(1e6 / o_.rate_hz));
  dt_s_ = static_cast<double>(period_us_) * 1e-6;
  duration_s_ = o_.duration_s > 0 ? o_.duration_s : s_.duration_s;

  sim::PlantConfig pc;
  pc.control_period_s = dt_s_;
  pc.integrator = o_.dormand_prince ? sim::Integrator::kDormandPrince45 : sim::Integrator::kFixedStep;
  pc.slope_roll_rad = s_.slope_roll_rad;
  pc.slope_pitch_rad = s_.slope_pitch_rad;
  if (plant_.configure(boom, truck_, m_.config.stability, pc) != sim::PlantStatus::kOk) {
    error = "the plant refused its configuration (boom, truck or step)";
    return false;
  }
  Vec q0;
  for (int i = 0; i < N; ++i) q0[i] = s_.start_q[static_cast<std::size_t>(i)];
  plant_.reset(q0);
  // The simulated sensors: the defaults, with what the scenario's [sensors] states.
  sim::SensorConfig<N> position = detail::default_sensors(boom);
  sim::EffortSensorConfig<N> effort = detail::default_effort_sensors<N>(m_.config.control.executive.effort_max);
  const ScenarioSensors& ss = s_.sensors;
  for (std::size_t i = 0; i < static_cast<std::size_t>(N); ++i) {
    if (ss.position_quantum) position.quantum[i] = (*ss.position_quantum)[i];
    if (ss.position_noise) position.noise_std[i] = (*ss.position_noise)[i];
    if (ss.effort_noise) effort.noise_std[i] = (*ss.effort_noise)[i];
    if (ss.effort_bias) effort.bias[i] = (*ss.effort_bias)[i];
    if (ss.effort_quantum) effort.quantum[i] = (*ss.effort_quantum)[i];
  }
  if (ss.seed) {
    effort.seed = *ss.seed;
    position.seed = *ss.seed + 1;
  }
  if (ss.position_latency_s) position.latency_periods = static_cast<int>(std::llround(*ss.position_latency_s / dt_s_));
  int joint = -1;
  const sim::SensorConfigError pe = sim::check_sensor_config(position, joint);
  if (pe != sim::SensorConfigError::kOk || !sensors_.configure(position)) {
    error = std::string("scenario sensors: position sensors refused: ") + sim::to_string(pe) +
            (joint >= 0 ? " (joint " + std::to_string(joint + 1) + ")" : "");
    return false;
  }
  sensors_.reset(q0);
  if (!effort_sensors_.configure(effort)) {
    error = "scenario sensors: effort sensors refused";
    return false;
  }

  const bool lockstep = o_.can_interface.empty();
  t0_us_ = lockstep ? 1'000'000 : mono_clock_.now_us() + 100'000;
  boom_.configure(addressing_, kCommandTimeout_us, t0_us_);
  for (const ScenarioFault& f : s_.faults) {
    sim::FaultWindow w;
    if (!sim::parse_fault_kind(f.kind.c_str(), w.kind)) {
      error = "unknown fault '" + f.kind + "'";
      return false;
    }
    w.start_us = t0_us_ + static_cast<std::uint64_t>(std::llround(f.start_s * 1e6));
    w.end_us = t0_us_ + static_cast<std::uint64_t>(std::llround(f.end_s * 1e6));
    w.joint = f.joint;
    w.magnitude = f.magnitude;
    const sim::FaultWindowError e = sim::check_fault_window(w, N);
    if (e != sim::FaultWindowError::kOk || !boom_.add_fault(w)) {
      error = "fault " + f.kind + ": " + sim::to_string(e);
      return false;
    }
    FaultReaction r;
    r.kind = f.kind;
    r.start_s = f.start_s;
    r.end_s = f.end_s;
    reactions_.push_back(r);
  }

  // The chassis tilt sensor, when the machine has one: SSI2 from the true attitude.
  tilt_setup_ = config::tilt_sensor_setup_from(m_.config.tilt);
  sim::TiltSensorConfig tc;
  tc.source_address = tilt_setup_.receiver.source_address;
  if (!tilt_sensor_.configure(tc, t0_us_, true_attitude())) {
    error = "tilt sensor configuration refused";
    return false;
  }

  hal::CanFilterList boom_filters;
  hal::add_filters_for_sender<double, N>(boom_filters, addressing_, can::Sender::kEcu);
  if (lockstep) {
    bus_ = std::make_unique<hal::InProcessBus>(sim_clock_);
    boom_port_ = std::make_unique<hal::InProcessNode>(*bus_, boom_filters);
    operator_port_ = std::make_unique<hal::InProcessNode>(*bus_, hal::CanFilterList{});
    hal::EcuReceiveConfig ecu_rx;
    ecu_rx.addressing = addressing_;
    hal::CanFilterList ecu_filters;
    ecu_rx.tilt_sensor = tilt_setup_.present;
    ecu_rx.tilt_source_address = tilt_setup_.receiver.source_address;
    if (!hal::ecu_receive_filters<double, N>(ecu_rx, ecu_filters)) {
      error = "the ECU's receive filter does not fit the filter list";
      return false;
    }
    ecu_port_ = std::make_unique<hal::InProcessNode>(*bus_, ecu_filters);
    boom_bus_ = boom_port_.get();
    operator_bus_ = operator_port_.get();
    ecu::ExecutiveConfig<double, N> ec = config::executive_config_from<N>(m_.config, m_.model, dt_s_);
    ec.controller = o_.controller;
    ecu_ = std::make_unique<ecu::EcuNode<double, N>>();
    if (!ecu_->set_tilt_sensor(tilt_setup_)) {
      error = "the ECU refused its tilt sensor configuration ([sensors.tilt])";
      return false;
    }
    // The ECU's boom is the machine file's: it is not told the scenario's payload.
    const ecu::ExecutiveConfigError e = ecu_->configure(m_.model, truck_, ec, addressing_, t0_us_);
    if (e != ecu::ExecutiveConfigError::kOk) {
      error = std::string("the ECU refused its configuration: ") + ecu::to_string(e);
      // The fault times are seconds in the file: name what their ticks at this rate break.
      if (e == ecu::ExecutiveConfigError::kFault) {
        error += std::string(": [control.fault] at ") + std::to_string(static_cast<long>(std::lround(1.0 / dt_s_))) +
                 " Hz: " + control::to_string(control::validate(ec.fault));
      }
      return false;
    }
  } else {
    socket_ = std::make_unique<hal::SocketCanBus>(mono_clock_);
    hal::SocketCanConfig cfg;
    cfg.filters = boom_filters;
    const hal::CanStatus st = socket_->open(o_.can_interface.c_str(), cfg);
    if (st != hal::CanStatus::kOk && st != hal::CanStatus::kLinkDown) {
      error = "cannot open CAN interface '" + o_.can_interface + "': " + hal::to_string(st);
      return false;
    }
    boom_bus_ = socket_.get();
    operator_bus_ = socket_.get();
  }
  // The bus capture: in lockstep the bus shows it every frame on the wire; over
  // SocketCAN send_all and drain_boom record what this process sends and receives.
  if (!o_.candump_path.empty()) {
    if (!candump_.open(o_.candump_path, lockstep ? "can0" : o_.can_interface)) {
      error = "cannot write " + o_.candump_path + ".tmp (--candump)";
      return false;
    }
    capturing_ = true;
    if (bus_) bus_->set_monitor(&candump_);
  }
  setup_log();
  if (!log_.open(o_.out_dir + "/run.csv")) {
    error = "cannot write " + o_.out_dir + "/run.csv";
    return false;
  }
  return true;
}

template <int N>
void SimRun<N>::setup_log() {
  const auto& names = m_.config.joint_names;
  auto unit = [&](std::size_t i, const char* rev, const char* pri) {
    return m_.model.type[i] == JointType::kPrismatic ? pri : rev;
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
}

template <int N>
void SimRun<N>::send_all(hal::CanBus& bus, const can::Frame* frames, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const hal::CanStatus st = bus.send(frames[i]);
    // Over SocketCAN the capture records what left this process, at the send time.
    if (capturing_ && !bus_ && st == hal::CanStatus::kOk) {
      can::Frame sent = frames[i];
      sent.timestamp_us = mono_clock_.now_us();
      candump_.on_wire(sent);
    }
  }
}

template <int N>
void SimRun<N>::publish(std::uint64_t now_us) {
  typename sim::BoomCanNode<N>::TxFrames tx;
  const bool bus_down = boom_.fault_active(sim::FaultKind::kBusDown, now_us);
  if (bus_) bus_->set_link_up(!bus_down);
  boom_.publish(now_us, sensors_.measure(plant_.sample().q),
                effort_sensors_.measure(plant_.sample().effort_applied), tx);
  if (o_.ecu_timing && o_.ecu_timing->frame_gap_us > 0) {
    // The boom node's frames leave one after another, frame_gap_us apart: an ECU tick
    // may fall between the frames of one sample (ecu_ticks_before delivers them).
    for (std::size_t i = 0; i < tx.count; ++i) {
      const auto at = now_us + static_cast<std::uint64_t>(std::llround(o_.ecu_timing->frame_gap_us * static_cast<double>(i)));
      if (deferred_count_ < deferred_.size()) deferred_[deferred_count_++] = {at, tx.frames[i]};
    }
  } else {
    send_all(*boom_bus_, tx.frames.data(), tx.count);
  }
  boom_.flood_frames(now_us, tx);
  send_all(*boom_bus_, tx.frames.data(), tx.count);
  publish_tilt(now_us);
}

template <int N>
sim::ChassisAttitude SimRun<N>::true_attitude() const {
  return sim::chassis_attitude(s_.slope_roll_rad, s_.slope_pitch_rad, plant_.sample().truck);
}

// The tilt sensor is a node of its own on the truck's bus (same wire, its own source
// address); on a truck without one ([sensors.tilt] present = false) nothing is sent.
template <int N>
void SimRun<N>::publish_tilt(std::uint64_t now_us) {
  if (!tilt_setup_.present) return;
  can::Frame f;
  if (tilt_sensor_.publish(now_us, true_attitude(), sim::tilt_fault_at(boom_.faults(), now_us), f)) {
    boom_bus_->send(f);
  }
}

template <int N>
void SimRun<N>::operator_step(std::uint64_t now_us) {
  const double t_s = static_cast<double>(now_us - t0_us_) * 1e-6;
  // A set point whose time has come waits until the ECU reports it is running (as an
  // operator waits for the console's ready light): the ECU refuses moves in INIT,
  // HOLD and FAULT.
  while (next_set_point_ < s_.set_points.size() && s_.set_points[next_set_point_].time_s <= t_s + 1e-9) {
    pending_set_point_ = next_set_point_++;
    have_pending_ = true;
  }
  const sim::EcuTelemetry& tel = boom_.telemetry();
  const bool running = tel.controller_status.has && tel.controller_status.value.mode == can::ControllerMode::kActive;
  bool changed = false;
  if (have_pending_ && running) {
    const ScenarioSetPoint& p = s_.set_points[pending_set_point_];
    have_pending_ = false;
    Vec target;
    for (std::size_t i = 0; i < static_cast<std::size_t>(N); ++i) {
      set_point_.position_rad_or_m[i] = p.q[i];
      target[static_cast<int>(i)] = p.q[i];
    }
    set_point_.move_time_s = p.move_time_s;
    ++set_point_.sequence;
    sending_set_point_ = true;
    changed = true;
    meter_.set_point(t_s, target, plant_.sample().q);
    path_from_ = plant_.sample().q;
    path_to_ = target;
    have_path_ = true;
  }
  // The console repeats its set point at 10 Hz; a new one goes out at once.
  if (!sending_set_point_ || (!changed && now_us - last_set_point_us_ < 100'000)) return;
  last_set_point_us_ = now_us;
  std::array<can::Frame, Set::SetPoint::kSpec.frames> frames{};
  if (can::encode_all<typename Set::SetPoint>(set_point_, set_point_counter_, addressing_, frames) ==
      can::EncodeStatus::kOk) {
    send_all(*operator_bus_, frames.data(), frames.size());
    ++set_points_sent_;
  }
  set_point_counter_ = can::next_alive_counter(set_point_counter_);
}

template <int N>
void SimRun<N>::ecu_step(std::uint64_t now_us) {
  if (!ecu_) return;
  if (boom_.fault_active(sim::FaultKind::kEcuStall, now_us)) {
    ++stalled_ticks_;  // the ECU's tick is stuck: nothing read, nothing sent
    return;
  }
  std::array<can::Frame, 32> frames{};
  for (;;) {
    std::size_t n = 0;
    ecu_port_->receive(frames, n);
    for (std::size_t i = 0; i < n; ++i) ecu_->receive(frames[i], now_us);
    if (n < frames.size()) break;
  }
  typename ecu::EcuNode<double, N>::TxFrames tx;
  ecu_->step(now_us, stalled_ticks_, tx);
  stalled_ticks_ = 0;
  send_all(*ecu_port_, tx.frames.data(), tx.count);
}

template <int N>
void SimRun<N>::schedule_ecu_tick() {
  const EcuTiming& t = *o_.ecu_timing;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ++ecu_release_;
  // At most 8 releases in a row skipped: a bounded stall.
  for (int k = 0; k < 8 && u(ecu_rng_) < t.skip_rate; ++k) {
    ++ecu_release_;
    ++stalled_ticks_;
    ++ecu_skipped_releases_;
  }
  const double release_us = static_cast<double>(t0_us_ + ecu_release_ * period_us_) + t.phase_us;
  const auto wake_us = static_cast<std::uint64_t>(std::llround(release_us + t.jitter_us * u(ecu_rng_)));
  next_ecu_tick_us_ = std::max(wake_us, next_ecu_tick_us_ + 1);
}

template <int N>
void SimRun<N>::send_deferred_until(std::uint64_t t_us) {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < deferred_count_; ++i) {
    if (deferred_[i].at_us <= t_us) {
      sim_clock_.set_us(deferred_[i].at_us);
      boom_bus_->send(deferred_[i].frame);
    } else {
      deferred_[kept++] = deferred_[i];
    }
  }
  deferred_count_ = kept;
}

template <int N>
void SimRun<N>::ecu_ticks_before(std::uint64_t now_us) {
  while (next_ecu_tick_us_ < now_us) {
    send_deferred_until(next_ecu_tick_us_);
    sim_clock_.set_us(next_ecu_tick_us_);
    ecu_step(next_ecu_tick_us_);
    schedule_ecu_tick();
  }
  send_deferred_until(now_us);
  sim_clock_.set_us(now_us);
}

template <int N>
void SimRun<N>::follow_path(const Vec& q, bool running) {
  if (!have_path_ || !running) return;
  for (int i = 0; i < N; ++i) {
    const double lo = std::fmin(path_from_[i], path_to_[i]);
    const double hi = std::fmax(path_from_[i], path_to_[i]);
    max_path_deviation_ = std::fmax(max_path_deviation_, std::fmax(lo - q[i], q[i] - hi));
  }
}

template <int N>
void SimRun<N>::drain_boom(std::uint64_t now_us) {
  std::array<can::Frame, 32> frames{};
  for (;;) {
    std::size_t n = 0;
    boom_bus_->receive(frames, n);
    for (std::size_t i = 0; i < n; ++i) {
      if (capturing_ && !bus_) candump_.on_wire(frames[i]);  // stamped on receipt by the socket
      boom_.receive(frames[i], now_us);
    }
    if (n < frames.size()) break;
  }
}

template <int N>
void SimRun<N>::log_row(double t_s, const sim::ActuatorCommand<N>& cmd) {
  const sim::PlantSample<N>& p = plant_.sample();
  log_.set(col_.t, t_s);
  for (int i = 0; i < N; ++i) {
    log_.set(col_.q + i, p.q[i]);
    log_.set(col_.qd + i, p.qd[i]);
    // The ECU's reference: known here only in lockstep (not sent on the bus).
    log_.set(col_.q_ref + i, ecu_ ? ecu_->output().reference.q[i] : std::nan(""));
    // And its estimate of the joint state (lockstep only, like the reference).
    log_.set(col_.q_est + i, ecu_ ? ecu_->output().estimate.q[i] : std::nan(""));
    log_.set(col_.qd_est + i, ecu_ ? ecu_->output().estimate.qd[i] : std::nan(""));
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
  const sim::EcuTelemetry& tel = boom_.telemetry();
  log_.set(col_.ecu_mode, tel.controller_status.has ? static_cast<double>(static_cast<int>(tel.controller_status.value.mode)) : -1);
  log_.set(col_.fault_code, tel.controller_status.has ? tel.controller_status.value.fault_code : 0);
  log_.set(col_.envelope_scale, tel.envelope_status.has ? tel.envelope_status.value.velocity_scale : 1.0);
  log_.set(col_.envelope_reason, tel.envelope_status.has ? static_cast<double>(static_cast<int>(tel.envelope_status.value.reason)) : 0);
  log_.set(col_.ecu_margin, tel.envelope_status.has ? tel.envelope_status.value.margin_m : std::nan(""));
  log_.set(col_.ecu_margin_predicted,
           tel.envelope_status.has ? tel.envelope_status.value.margin_predicted_m : std::nan(""));
  log_.set(col_.payload_true, plant_model_.payload.mass_kg);
  log_.set(col_.payload_estimate, tel.payload_estimate.has ? tel.payload_estimate.value.mass_kg : std::nan(""));
  log_.set(col_.payload_believed,
           tel.payload_estimate.has ? tel.payload_estimate.value.believed_mass_kg : std::nan(""));
  const sim::ChassisAttitude truth = true_attitude();
  log_.set(col_.attitude_true, truth.roll_rad);
  log_.set(col_.attitude_true + 1, truth.pitch_rad);
  const bool estimated = ecu_ && tilt_setup_.present;
  log_.set(col_.attitude_est, estimated ? ecu_->input().chassis_roll_rad : std::nan(""));
  log_.set(col_.attitude_est + 1, estimated ? ecu_->input().chassis_pitch_rad : std::nan(""));
  log_.write_row();
}

template <int N>
void SimRun<N>::observe(double t_s, const sim::ActuatorCommand<N>& cmd) {
  const sim::PlantSample<N>& p = plant_.sample();
  meter_.sample(t_s, p.q);
  min_cop_margin_m_ = std::fmin(min_cop_margin_m_, p.stability.cop_margin_m);
  min_load_ratio_ = std::fmin(min_load_ratio_, p.stability.min_load_ratio);
  for (bool l : p.wheel_loads.lifted) any_lifted_ = any_lifted_ || l;
  tipped_ = tipped_ || p.stability.tip_over;
  min_force_angle_Nrad_ = std::fmin(min_force_angle_Nrad_, p.stability.force_angle_Nrad);
  min_applied_force_angle_Nrad_ = std::fmin(min_applied_force_angle_Nrad_, p.stability.applied_force_angle_Nrad);
  applied_tip_over_periods_ += p.stability.applied_tip_over ? 1U : 0U;
  if (cmd.mode == sim::ActuatorMode::kEffort) ++effort_periods_;
  const sim::EcuTelemetry& tel = boom_.telemetry();
  const bool known = tel.controller_status.has;
  const can::ControllerMode mode = known ? tel.controller_status.value.mode : can::ControllerMode::kInit;
  const bool running = known && mode == can::ControllerMode::kActive;
  follow_path(p.q, running);
  if (tel.payload_estimate.has) {
    const double at_s = static_cast<double>(tel.payload_estimate.time_us - t0_us_) * 1e-6;
    if (payload_estimates_.empty() || payload_estimates_.back().first != at_s) {
      payload_estimates_.emplace_back(at_s, tel.payload_estimate.value.mass_kg);
    }
  }
  for (FaultReaction& r : reactions_) {
    if (t_s + 1e-9 < r.start_s) continue;
    const std::string state = known ? controller_mode_name(mode) : "silent";
    if (!r.detected_after_ms && !running) {
      r.detected_after_ms = (t_s - r.start_s) * 1e3;
      r.reaction = state;
      r.last_state = state;
    } else if (r.detected_after_ms && !r.recovered_at_s && !running && state != r.last_state) {
      r.reaction += "->" + state;  // e.g. hold->fault
      r.last_state = state;
    }
    if (r.detected_after_ms && !r.recovered_at_s && t_s >= r.end_s && running) r.recovered_at_s = t_s;
    // Driven while the ECU said it was not running: a period in effort mode in which
    // some joint sped up (by more than 1 mrad/s or 1 mm/s); holding or braking is not driving.
    if (!running && cmd.mode == sim::ActuatorMode::kEffort &&
        (p.qd.cwiseAbs() - last_qd_.cwiseAbs()).maxCoeff() > 1e-3) {
      ++r.driven_while_not_running;
    }
  }
}

template <int N>
int SimRun<N>::run(const std::atomic<bool>* stop) {
  last_qd_ = plant_.sample().qd;
  if (o_.ecu_timing) {
    ecu_rng_.seed(o_.ecu_timing->seed);
    ecu_release_ = 0;
    std::uniform_real_distribution<double> u(0.0, 1.0);
    next_ecu_tick_us_ = static_cast<std::uint64_t>(
        std::llround(static_cast<double>(t0_us_) + o_.ecu_timing->phase_us + o_.ecu_timing->jitter_us * u(ecu_rng_)));
  }
  const auto wall_start = std::chrono::steady_clock::now();
  const std::uint64_t periods = static_cast<std::uint64_t>(std::llround(duration_s_ / dt_s_));
  const bool tty = isatty(STDERR_FILENO) != 0;
  double next_progress_s = 2.0;
  bool printed_progress = false;
  bool interrupted = false;
  for (std::uint64_t k = 0; k <= periods; ++k) {
    const std::uint64_t now_us = t0_us_ + k * period_us_;
    const double t_s = static_cast<double>(k) * dt_s_;
    if (stop != nullptr && stop->load(std::memory_order_relaxed)) {
      interrupted = true;
      break;
    }
    if (socket_) {
      detail::sleep_until_us(now_us);
    } else if (o_.ecu_timing) {
      ecu_ticks_before(now_us);
    } else {
      sim_clock_.set_us(now_us);
    }
    publish(now_us);
    operator_step(now_us);
    if (!o_.ecu_timing) ecu_step(now_us);
    drain_boom(now_us);
    const sim::ActuatorCommand<N> cmd = boom_.command(now_us);
    log_row(t_s, cmd);
    observe(t_s, cmd);
    last_qd_ = plant_.sample().qd;
    ++periods_;
    if (k == periods) break;  // the last row is the state at the end
    Vec effort;
    for (int i = 0; i < N; ++i) effort[i] = cmd.effort_Nm_or_N[static_cast<std::size_t>(i)];
    plant_.advance(effort, cmd.mode);
    if (o_.progress && (k % 100) == 0) {
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
      if (wall >= next_progress_s) {
        std::fprintf(stderr, "%sboomrt sim: %s  t = %6.2f of %.2f s  (%.1f s wall)%s", tty ? "\r" : "",
                     s_.name.c_str(), t_s, duration_s_, wall, tty ? "" : "\n");
        next_progress_s = wall + (tty ? 0.5 : 5.0);
        printed_progress = true;
      }
    }
  }
  if (printed_progress && tty) std::fputc('\n', stderr);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (!log_.finish()) {
    std::fprintf(stderr, "boomrt sim: cannot write %s\n", log_.path().c_str());
    return 1;
  }
  if (capturing_) {
    if (bus_) bus_->set_monitor(nullptr);
    capturing_ = false;
    if (!candump_.finish()) {
      std::fprintf(stderr, "boomrt sim: cannot write %s (--candump)\n", candump_.path().c_str());
      return 1;
    }
  }
  std::string plot_error;
  if (o_.plots) {
    std::vector<PlotSpec> plots;
    const auto& names = m_.config.joint_names;
    PlotSpec angles{"joint_angles.png", "joint angles", "angle [deg]", {}, false};
    PlotSpec ext{"joint_extension.png", "prismatic joints", "extension [m]", {}, false};
    PlotSpec torques{"joint_torques.png", "applied joint torques / forces", "torque [N m] / force [N]", {}, false};
    for (std::size_t i = 0; i < static_cast<std::size_t>(N); ++i) {
      const bool pri = m_.model.type[i] == JointType::kPrismatic;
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
    if (!write_plots(o_.out_dir, log_.path(), log_.header(), plots, s_.name, plot_error)) {
      std::fprintf(stderr, "boomrt sim: plots not written: %s\n", plot_error.c_str());
    }
  }
  std::string error;
  if (!write_summary(interrupted, wall_s, plot_error, error)) {
    std::fprintf(stderr, "boomrt sim: %s\n", error.c_str());
    return 1;
  }
  return 0;
}

template <int N>
void SimRun<N>::print_digest(std::FILE* out) const {
  const auto& names = m_.config.joint_names;
  const std::optional<double> ts = meter_.settling_time_s();
  std::fprintf(out, "\n%s (%s): %s\n", s_.name.c_str(), ecu::to_string(o_.controller), s_.description.c_str());
  if (ts) {
    std::fprintf(out, "  settled (every joint within 0.5 deg / 5 mm of its set point) %.3f s after the set point\n", *ts);
  } else {
    std::fprintf(out, "  NOT settled within 0.5 deg / 5 mm by the end of the run%s\n", unsettled_reason().c_str());
  }
  if (ecu_ && ecu_->output().counters.moves_resumed > 0) {
    std::fprintf(out, "  the move a HOLD interrupted was resumed %u time(s): the set point stands\n",
                 static_cast<unsigned>(ecu_->output().counters.moves_resumed));
  }
  const Vec os = meter_.overshoot_percent();
  const Vec sse = meter_.steady_state_error();
  std::fprintf(out, "  %-12s %14s %12s %18s\n", "joint", "set point", "overshoot", "steady-state error");
  for (std::size_t i = 0; i < static_cast<std::size_t>(N); ++i) {
    const bool pri = m_.model.type[i] == JointType::kPrismatic;
    const double k = pri ? 1.0 : 180.0 / 3.14159265358979323846;
    std::fprintf(out, "  %-12s %10.4f %-3s %10.2f %% %14.4f %s\n", names[i].c_str(), meter_.target()[static_cast<int>(i)] * k,
                 pri ? "m" : "deg", os[static_cast<int>(i)], sse[static_cast<int>(i)] * k, pri ? "m" : "deg");
  }
  std::fprintf(out, "  stability: min CoP margin %.3f m, min wheel-load ratio %.3f%s%s\n", min_cop_margin_m_,
               min_load_ratio_, any_lifted_ ? ", a wheel LIFTED" : "", tipped_ ? ", TIP-OVER" : "");
  for (const FaultReaction& r : reactions_) {
    std::fprintf(out, "  fault %-15s %.3f-%.3f s: ", r.kind.c_str(), r.start_s, r.end_s);
    if (r.detected_after_ms) {
      std::fprintf(out, "ECU -> %s after %.0f ms", r.reaction.c_str(), *r.detected_after_ms);
    } else {
      std::fprintf(out, "ECU stayed running");
    }
    if (r.recovered_at_s) std::fprintf(out, ", running again at %.3f s", *r.recovered_at_s);
    std::fprintf(out, "\n");
  }
  std::fprintf(out, "  files: %s/run.csv, summary.json, *.png\n", o_.out_dir.c_str());
}

// Why the boom did not settle, as far as the ECU says (empty when it does not say).
template <int N>
std::string SimRun<N>::unsettled_reason() const {
  const sim::EcuTelemetry& tel = boom_.telemetry();
  if (tel.controller_status.has && tel.controller_status.value.mode == can::ControllerMode::kFault) {
    const auto cause = static_cast<control::FaultCause>(tel.controller_status.value.fault_code & 0xFFU);
    return std::string(": the ECU latched FAULT (") + control::to_string(cause) + ")";
  }
  if (tel.controller_status.has && tel.controller_status.value.mode != can::ControllerMode::kActive) {
    return std::string(": the ECU is in ") + controller_mode_name(tel.controller_status.value.mode);
  }
  if (ecu_ && ecu_->output().counters.overload_refused_set_points > 0) {
    return ": the set point was refused (payload over the rated capacity)";
  }
  if (ecu_ && ecu_->output().counters.set_points_refused > 0) return ": a set point was refused";
  if (tel.envelope_status.has && tel.envelope_status.value.reason != can::EnvelopeState::kClear &&
      tel.envelope_status.value.velocity_scale < 1.0) {
    return ": the stability envelope holds the move back";
  }
  return "";
}

template <int N>
bool SimRun<N>::write_summary(bool interrupted, double wall_s, const std::string& plot_error,
                              std::string& error) {
  const sim::PlantSample<N>& p = plant_.sample();
  const sim::EcuTelemetry& tel = boom_.telemetry();
  JsonWriter j;
  j.begin_object();
  j.key("scenario").value(s_.name);
  j.key("description").value(s_.description);
  j.key("controller").value(ecu::to_string(o_.controller));
  j.key("config").value(m_.config.path);
  j.key("transport").value(socket_ ? "socketcan" : "in-process");
  j.key("can_interface").value(o_.can_interface);
  j.key("rate_hz").value(o_.rate_hz);
  j.key("integrator").value(o_.dormand_prince ? "dormand-prince-45" : "fixed-step");
  j.key("ecu_timing");
  if (o_.ecu_timing) {
    j.begin_object();
    j.key("phase_us").value(o_.ecu_timing->phase_us);
    j.key("jitter_us").value(o_.ecu_timing->jitter_us);
    j.key("skip_rate").value(o_.ecu_timing->skip_rate);
    j.key("seed").value(static_cast<double>(o_.ecu_timing->seed));
    j.key("frame_gap_us").value(o_.ecu_timing->frame_gap_us);
    j.key("skipped_releases").value(static_cast<double>(ecu_skipped_releases_));
    j.end_object();
  } else {
    j.null();
  }
  j.key("duration_s").value(duration_s_);
  j.key("simulated_s").value(static_cast<double>(periods_ - 1) * dt_s_);
  j.key("interrupted").value(interrupted);
  j.key("wall_time_s").value(wall_s);
  // Truth and belief: the plant's payload, the machine file's, and the ECU's estimate
  // as PayloadEstimate reported it (final; worst error over the last second).
  j.key("payload_true_kg").value(plant_model_.payload.mass_kg);
  j.key("payload_nominal_kg").value(m_.model.payload.mass_kg);
  j.key("payload_rated_kg").value(m_.config.control.executive.payload.rated_kg);
  j.key("payload_estimation").value(m_.config.control.executive.payload.estimate);
  const auto& pe = tel.payload_estimate;
  j.key("payload_estimate_kg");
  pe.has ? j.value(pe.value.mass_kg) : j.null();
  j.key("payload_estimate_sigma_kg");
  pe.has ? j.value(pe.value.mass_sigma_kg) : j.null();
  j.key("payload_estimate_valid").value(pe.has && pe.value.valid);
  j.key("payload_believed_kg");
  pe.has ? j.value(pe.value.believed_mass_kg) : j.null();
  j.key("payload_overload").value(pe.has && pe.value.overload);
  double worst_error = -1;
  const double last_t = static_cast<double>(periods_ - 1) * dt_s_;
  for (const auto& e : payload_estimates_) {
    if (e.first >= last_t - 1.0 - 1e-9) worst_error = std::fmax(worst_error, std::fabs(e.second - plant_model_.payload.mass_kg));
  }
  j.key("payload_estimate_error_kg");
  worst_error >= 0 ? j.value(worst_error) : j.null();
  j.key("start_q").numbers(s_.start_q);
  const Vec target = meter_.has_set_point() ? meter_.target() : p.q;
  j.key("setpoint").numbers(target);
  j.key("final_q").numbers(p.q);
  j.key("steady_state_error").numbers(meter_.steady_state_error());
  const std::optional<double> ts = meter_.settling_time_s();
  j.key("settling_time_s");
  if (ts) {
    j.value(*ts);
  } else {
    j.null();
  }
  j.key("settling_band").numbers(meter_.band());
  j.key("max_overshoot").numbers(meter_.overshoot());
  j.key("max_overshoot_percent").numbers(meter_.overshoot_percent());
  write_wrench(j, "final_cg_wrench", p.cg_wrench);
  write_wrench(j, "final_mount_wrench", p.mount_wrench);
  j.key("final_wheel_loads").numbers(p.wheel_loads.load_N);
  j.key("min_cop_margin_m").value(min_cop_margin_m_);
  j.key("min_load_ratio").value(min_load_ratio_);
  j.key("wheel_lifted").value(any_lifted_);
  j.key("tip_over").value(tipped_);
  j.key("min_force_angle_Nrad").value(min_force_angle_Nrad_);
  j.key("min_applied_force_angle_Nrad").value(min_applied_force_angle_Nrad_);
  j.key("applied_tip_over_periods").value(static_cast<double>(applied_tip_over_periods_));
  // The boom held at its final pose: the centre-of-pressure margin against the truck's
  // true attitude (slope + lean), and what a level-ground assumption would make of it.
  {
    Data<double, N> d;
    const double lean_roll = s_.slope_roll_rad + p.truck.roll_rad;
    const double lean_pitch = s_.slope_pitch_rad + p.truck.pitch_rad;
    const Vec3<double> g_true = truck::gravity_in_truck(truck_.gravity_mps2, lean_roll, lean_pitch);
    const Vec3<double> g_level = truck::gravity_in_truck(truck_.gravity_mps2, p.truck.roll_rad, p.truck.pitch_rad);
    const double m_true =
        truck::applied_cop_margin(truck_, truck::held_boom_cg_wrench(plant_model_, d, p.q, g_true), g_true);
    const double m_level =
        truck::applied_cop_margin(truck_, truck::held_boom_cg_wrench(plant_model_, d, p.q, g_level), g_level);
    j.key("final_held_margin_m").value(m_true);
    j.key("final_held_margin_level_ground_m").value(m_level);
    j.key("margin_overstated_by_level_ground_m").value(m_level - m_true);
  }
  j.key("ecu_final_mode").value(tel.controller_status.has ? controller_mode_name(tel.controller_status.value.mode)
                                                          : "silent");
  j.key("ecu_fault_code").value(tel.controller_status.has ? int(tel.controller_status.value.fault_code) : 0);
  j.key("set_points_sent").value(static_cast<double>(set_points_sent_));
  // How far the boom left the operator's path while the ECU reported RUN, and how far
  // it ended from the set point (the judge's view of "driven wrongly while running").
  j.key("max_path_deviation_while_running").value(max_path_deviation_);
  double end_error = 0;
  for (int i = 0; i < N; ++i) end_error = std::fmax(end_error, std::fabs(p.q[i] - target[i]));
  j.key("final_set_point_error").value(end_error);
  j.key("effort_periods").value(static_cast<double>(effort_periods_));
  // Chassis attitude at the end (ISO 8855): the plant's truth (slope + lean) and what
  // the ECU took from its tilt sensor (lockstep only; null over SocketCAN and on a
  // truck without the sensor).
  const sim::ChassisAttitude truth = true_attitude();
  j.key("attitude_true_rad").begin_object();
  j.key("roll").value(truth.roll_rad);
  j.key("pitch").value(truth.pitch_rad);
  j.end_object();
  j.key("attitude_estimate_rad");
  if (ecu_ && tilt_setup_.present) {
    j.begin_object();
    j.key("roll").value(ecu_->input().chassis_roll_rad);
    j.key("pitch").value(ecu_->input().chassis_pitch_rad);
    j.key("valid").value(ecu_->input().attitude_valid);
    j.end_object();
  } else {
    j.null();
  }
  const auto per_joint = [&](const char* key, const std::array<double, N>& v) {
    j.key(key).begin_array();
    for (const double x : v) j.value(x);
    j.end_array();
  };
  const sim::SensorConfig<N>& psc = sensors_.config();
  j.key("position_sensors").begin_object();
  per_joint("quantum", psc.quantum);
  per_joint("noise_std", psc.noise_std);
  j.key("latency_s").value(psc.latency_periods * dt_s_);
  j.end_object();
  const sim::EffortSensorConfig<N>& esc = effort_sensors_.config();
  j.key("effort_sensors").begin_object();
  per_joint("noise_std", esc.noise_std);
  per_joint("bias", esc.bias);
  per_joint("quantum", esc.quantum);
  per_joint("full_scale", esc.full_scale);
  j.key("seed").value(static_cast<double>(esc.seed));
  j.end_object();
  const sim::TiltSensorCounters& tsc = tilt_sensor_.counters();
  j.key("tilt_sensor").begin_object();
  j.key("present").value(tilt_setup_.present);
  j.key("frames_sent").value(static_cast<double>(tsc.frames_sent));
  j.key("silenced_slots").value(static_cast<double>(tsc.silenced_slots));
  j.key("faulted_frames").value(static_cast<double>(tsc.faulted_frames));
  j.key("noise_std_rad").value(tilt_sensor_.config().noise_std_rad);
  j.key("latency_s").value(tilt_sensor_.latency_s());
  j.end_object();
  if (ecu_) {
    const auto& c = ecu_->output().counters;
    j.key("ecu_counters").begin_object();
    j.key("ticks").value(static_cast<double>(c.ticks));
    j.key("set_points_accepted").value(static_cast<double>(c.set_points_accepted));
    j.key("set_points_refused").value(static_cast<double>(c.set_points_refused));
    j.key("envelope_limited_ticks").value(static_cast<double>(c.envelope_limited_ticks));
    j.key("truck_rejected_steps").value(static_cast<double>(c.truck_rejected_steps));
    j.key("moves_resumed").value(static_cast<double>(c.moves_resumed));
    const control::EstimatorCounters& ec = ecu_->executive().estimator_counters();
    j.key("estimator_accepted").value(static_cast<double>(ec.samples_accepted));
    j.key("estimator_missed").value(static_cast<double>(ec.samples_missed));
    j.key("estimator_rejected_jump").value(static_cast<double>(ec.rejected_jump));
    j.key("estimator_reacquired").value(static_cast<double>(ec.reacquired));
    const control::PayloadCounters& pc = ecu_->executive().payload_counters();
    j.key("payload_updates").value(static_cast<double>(pc.updates));
    j.key("payload_skipped_motion").value(static_cast<double>(pc.skipped_motion));
    j.key("payload_restarts").value(static_cast<double>(pc.restarts));
    j.key("overload_ticks").value(static_cast<double>(c.overload_ticks));
    j.key("overload_refused_set_points").value(static_cast<double>(c.overload_refused_set_points));
    const control::FaultCounters& fc = ecu_->executive().fault_monitor().counters();
    j.key("holds").value(static_cast<double>(fc.holds));
    j.key("recoveries").value(static_cast<double>(fc.recoveries));
    j.key("faults").value(static_cast<double>(fc.faults));
    j.key("attitude_holds").value(static_cast<double>(fc.attitude_holds));
    const ecu::EcuNodeCounters& nc = ecu_->counters();
    const can::TiltCounters& tc = ecu_->tilt_sensor().counters();
    j.key("tilt_frames").value(static_cast<double>(nc.tilt_frames));
    j.key("tilt_frames_accepted").value(static_cast<double>(nc.tilt_frames_accepted));
    j.key("tilt_frames_rejected").value(static_cast<double>(nc.tilt_frames_rejected));
    j.key("tilt_frames_ignored").value(static_cast<double>(nc.tilt_frames_ignored));
    j.key("tilt_invalid").value(static_cast<double>(tc.bad_dlc + tc.sensor_error + tc.not_available + tc.out_of_range));
    j.key("tilt_not_fully_functional").value(static_cast<double>(tc.not_fully_functional));
    j.key("tilt_implausible_range").value(static_cast<double>(tc.implausible_range));
    j.key("tilt_implausible_rate").value(static_cast<double>(tc.implausible_rate));
    j.key("tilt_timeout_events").value(static_cast<double>(tc.timeout_events));
    j.key("attitude_invalid_ticks").value(static_cast<double>(nc.attitude_invalid_ticks));
    j.key("transitions").begin_array();
    const auto& log = ecu_->transitions();
    for (std::size_t k = 0; k < log.size(); ++k) {
      const auto& e = log.at(k);
      j.begin_object();
      j.key("t_s").value(static_cast<double>(e.time_us - t0_us_) * 1e-6);
      j.key("from").value(control::to_string(e.from));
      j.key("to").value(control::to_string(e.to));
      j.key("cause").value(static_cast<double>(static_cast<int>(e.cause)));
      j.end_object();
    }
    j.end_array();
    j.end_object();
  }
  const sim::BoomNodeCounters& bc = boom_.counters();
  j.key("boom_node").begin_object();
  j.key("position_samples_sent").value(static_cast<double>(bc.position_samples_sent));
  j.key("command_samples").value(static_cast<double>(bc.command_samples));
  j.key("command_timeouts").value(static_cast<double>(bc.command_timeouts));
  j.key("command_timeout_periods").value(static_cast<double>(bc.command_timeout_periods));
  j.key("command_foreign_source").value(static_cast<double>(bc.command_foreign_source));
  j.key("flood_frames_sent").value(static_cast<double>(bc.flood_frames_sent));
  j.end_object();
  j.key("faults").begin_array();
  for (const FaultReaction& r : reactions_) {
    j.begin_object();
    j.key("kind").value(r.kind);
    j.key("start_s").value(r.start_s);
    j.key("end_s").value(r.end_s);
    j.key("detected_after_ms");
    if (r.detected_after_ms) {
      j.value(*r.detected_after_ms);
    } else {
      j.null();
    }
    j.key("reaction").value(r.reaction);
    j.key("recovered_at_s");
    if (r.recovered_at_s) {
      j.value(*r.recovered_at_s);
    } else {
      j.null();
    }
    j.key("driven_while_not_running_periods").value(static_cast<double>(r.driven_while_not_running));
    j.end_object();
  }
  j.end_array();
  j.key("csv").value("run.csv");
  j.key("csv_rows").value(static_cast<double>(log_.rows()));
  if (!o_.candump_path.empty()) {
    j.key("candump").begin_object();
    j.key("file").value(o_.candump_path);
    j.key("frames").value(static_cast<double>(candump_.frames()));
    j.end_object();
  } else {
    j.key("candump").null();
  }
  j.key("plots_error").value(plot_error);
  j.end_object();
  summary_json_ = j.str() + "\n";
  const std::string path = o_.out_dir + "/summary.json";
  if (!write_file_atomically(path, summary_json_)) {
    error = "cannot write " + path;
    return false;
  }
  return true;
}

}  // namespace boomrt::cli
