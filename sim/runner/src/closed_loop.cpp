#include "boomrt/sim/closed_loop.hpp"

#include <time.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "boomrt/dynamics/tip_kinematics.hpp"
#include "boomrt/hal/message_filters.hpp"
#include "boomrt/machine_file/executive_config.hpp"
#include "boomrt/machine_file/tilt_sensor_config.hpp"
#include "boomrt/sim/tilt_faults.hpp"

namespace boomrt::cli {
namespace {

// The actuators stop following commands that are older than this (load-holding valves close).
constexpr std::uint64_t kCommandTimeout_us = 20'000;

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

void sleep_until_us(std::uint64_t t_us) {
  timespec ts;
  ts.tv_sec = static_cast<time_t>(t_us / 1000000);
  ts.tv_nsec = static_cast<long>((t_us % 1000000) * 1000);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
  }
}

}  // namespace

template <int N>
Model<double, N> true_boom(const Model<double, N>& machine, const Scenario& s) {
  Model<double, N> m = machine;
  PayloadParams<double> pl = machine.payload;
  if (s.payload_kg) pl.mass_kg = *s.payload_kg;
  if (s.payload_offset_m) pl.offset_m = Vec3<double>((*s.payload_offset_m)[0], (*s.payload_offset_m)[1], (*s.payload_offset_m)[2]);
  set_payload(m, unloaded_last_body(machine), pl);
  return m;
}

template <int N>
bool ClosedLoop<N>::prepare(std::string& error) {
  plant_model_ = true_boom(m_.model, s_);
  period_us_ = static_cast<std::uint64_t>(std::llround(1e6 / o_.rate_hz));
  dt_s_ = static_cast<double>(period_us_) * 1e-6;
  duration_s_ = o_.duration_s > 0 ? o_.duration_s : s_.duration_s;

  sim::PlantConfig pc;
  pc.control_period_s = dt_s_;
  pc.integrator = o_.dormand_prince ? sim::Integrator::kDormandPrince45 : sim::Integrator::kFixedStep;
  pc.slope_roll_rad = s_.slope_roll_rad;
  pc.slope_pitch_rad = s_.slope_pitch_rad;
  if (plant_.configure(plant_model_, truck_, m_.config.stability, pc) != sim::PlantStatus::kOk) {
    error = "the plant refused its configuration (boom, truck or step)";
    return false;
  }
  Vec q0;
  for (int i = 0; i < N; ++i) q0[i] = s_.start_q[static_cast<std::size_t>(i)];
  plant_.reset(q0);
  if (!prepare_sensors(error)) return false;
  sensors_.reset(q0);

  const bool lockstep = o_.can_interface.empty();
  t0_us_ = lockstep ? 1'000'000 : mono_clock_.now_us() + 100'000;
  boom_.configure(addressing_, kCommandTimeout_us, t0_us_);
  if (!prepare_faults(error)) return false;

  // The chassis tilt sensor, when the machine has one: SSI2 from the true attitude.
  tilt_setup_ = config::tilt_sensor_setup_from(m_.config.tilt);
  sim::TiltSensorConfig tc;
  tc.source_address = tilt_setup_.receiver.source_address;
  if (!tilt_sensor_.configure(tc, t0_us_, true_attitude())) {
    error = "tilt sensor configuration refused";
    return false;
  }
  operator_.configure(s_.set_points, addressing_);

  hal::CanFilterList boom_filters;
  hal::add_filters_for_sender<double, N>(boom_filters, addressing_, can::Sender::kEcu);
  if (lockstep) {
    bus_ = std::make_unique<hal::InProcessBus>(sim_clock_);
    boom_port_ = std::make_unique<hal::InProcessNode>(*bus_, boom_filters);
    operator_port_ = std::make_unique<hal::InProcessNode>(*bus_, hal::CanFilterList{});
    boom_bus_ = boom_port_.get();
    operator_bus_ = operator_port_.get();
    return prepare_ecu(error);
  }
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
  return true;
}

// The simulated sensors: the defaults, with what the scenario's [sensors] states.
template <int N>
bool ClosedLoop<N>::prepare_sensors(std::string& error) {
  sim::SensorConfig<N> position = default_sensors(plant_model_);
  sim::EffortSensorConfig<N> effort = default_effort_sensors<N>(m_.config.control.executive.effort_max);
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
  if (!effort_sensors_.configure(effort)) {
    error = "scenario sensors: effort sensors refused";
    return false;
  }
  return true;
}

// The scenario's faults, as windows the boom node injects.
template <int N>
bool ClosedLoop<N>::prepare_faults(std::string& error) {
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
  }
  return true;
}

// The lockstep ECU on its own port of the in-process bus.
template <int N>
bool ClosedLoop<N>::prepare_ecu(std::string& error) {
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
  return true;
}

template <int N>
void ClosedLoop<N>::set_capture(hal::BusMonitor* capture) {
  capture_ = capture;
  if (bus_) bus_->set_monitor(capture);
}

template <int N>
void ClosedLoop<N>::send_all(hal::CanBus& bus, const can::Frame* frames, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const hal::CanStatus st = bus.send(frames[i]);
    // Over SocketCAN the capture records what left this process, at the send time.
    if (capture_ != nullptr && !bus_ && st == hal::CanStatus::kOk) {
      can::Frame sent = frames[i];
      sent.timestamp_us = mono_clock_.now_us();
      capture_->on_wire(sent);
    }
  }
}

template <int N>
void ClosedLoop<N>::publish(std::uint64_t now_us) {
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
sim::ChassisAttitude ClosedLoop<N>::true_attitude() const {
  return sim::chassis_attitude(s_.slope_roll_rad, s_.slope_pitch_rad, plant_.sample().truck);
}

template <int N>
Vec3<double> ClosedLoop<N>::reached_tip_m() const {
  const TipPose<double> pose = tip_pose(plant_model_, tip_data_, plant_.sample().q);
  return plant_model_.mount_position_m + plant_model_.R_mount * pose.p0_m;
}

// The tilt sensor is a node of its own on the truck's bus (same wire, its own source
// address); on a truck without one ([sensors.tilt] present = false) nothing is sent.
template <int N>
void ClosedLoop<N>::publish_tilt(std::uint64_t now_us) {
  if (!tilt_setup_.present) return;
  can::Frame f;
  if (tilt_sensor_.publish(now_us, true_attitude(), sim::tilt_fault_at(boom_.faults(), now_us), f)) {
    boom_bus_->send(f);
  }
}

template <int N>
void ClosedLoop<N>::operator_step(std::uint64_t now_us, PeriodObserver<N>& observer) {
  const double t_s = static_cast<double>(now_us - t0_us_) * 1e-6;
  const sim::EcuTelemetry& tel = boom_.telemetry();
  const bool running = tel.controller_status.has && tel.controller_status.value.mode == can::ControllerMode::kActive;
  typename OperatorConsole<N>::Output out;
  const bool send = operator_.step(now_us, t_s, running, out);
  if (out.started) observer.on_set_point(t_s, *out.started);
  if (out.tip_started) observer.on_tip_request(t_s, *out.tip_started, operator_.tip_sequence());
  if (send) send_all(*operator_bus_, out.frames.data(), out.count);
}

template <int N>
void ClosedLoop<N>::ecu_step(std::uint64_t now_us) {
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
void ClosedLoop<N>::send_deferred_until(std::uint64_t t_us) {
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
void ClosedLoop<N>::ecu_ticks_before(std::uint64_t now_us) {
  while (schedule_.next_tick_us() < now_us) {
    const std::uint64_t tick_us = schedule_.next_tick_us();
    send_deferred_until(tick_us);
    sim_clock_.set_us(tick_us);
    ecu_step(tick_us);
    stalled_ticks_ += schedule_.advance();
  }
  send_deferred_until(now_us);
  sim_clock_.set_us(now_us);
}

template <int N>
void ClosedLoop<N>::drain_boom(std::uint64_t now_us) {
  std::array<can::Frame, 32> frames{};
  for (;;) {
    std::size_t n = 0;
    boom_bus_->receive(frames, n);
    for (std::size_t i = 0; i < n; ++i) {
      if (capture_ != nullptr && !bus_) capture_->on_wire(frames[i]);  // stamped on receipt by the socket
      boom_.receive(frames[i], now_us);
    }
    if (n < frames.size()) break;
  }
}

template <int N>
LoopOutcome ClosedLoop<N>::run(const std::atomic<bool>* stop, PeriodObserver<N>& observer) {
  if (o_.ecu_timing) schedule_.start(*o_.ecu_timing, t0_us_, period_us_);
  const auto wall_start = std::chrono::steady_clock::now();
  const std::uint64_t periods = static_cast<std::uint64_t>(std::llround(duration_s_ / dt_s_));
  const bool tty = isatty(STDERR_FILENO) != 0;
  double next_progress_s = 2.0;
  bool printed_progress = false;
  LoopOutcome outcome;
  for (std::uint64_t k = 0; k <= periods; ++k) {
    const std::uint64_t now_us = t0_us_ + k * period_us_;
    const double t_s = static_cast<double>(k) * dt_s_;
    if (stop != nullptr && stop->load(std::memory_order_relaxed)) {
      outcome.interrupted = true;
      break;
    }
    if (socket_) {
      sleep_until_us(now_us);
    } else if (o_.ecu_timing) {
      ecu_ticks_before(now_us);
    } else {
      sim_clock_.set_us(now_us);
    }
    publish(now_us);
    operator_step(now_us, observer);
    if (!o_.ecu_timing) ecu_step(now_us);
    drain_boom(now_us);
    const sim::ActuatorCommand<N> cmd = boom_.command(now_us);
    observer.on_period(t_s, cmd);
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
  outcome.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return outcome;
}

template Model<double, 4> true_boom<4>(const Model<double, 4>&, const Scenario&);
template Model<double, 5> true_boom<5>(const Model<double, 5>&, const Scenario&);
template class ClosedLoop<4>;
template class ClosedLoop<5>;

}  // namespace boomrt::cli
