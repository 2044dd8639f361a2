#include "synthetic_tick.hpp"

#include <cmath>

namespace boomrt::loopbench {

namespace {
constexpr double kTwoPi = 6.283185307179586;

hal::CanFilterList filters_for(const can::MessageSpec& spec, const can::CanAddressing& a) {
  hal::CanFilterList list;
  for (unsigned k = 0; k < spec.frames; ++k) {
    hal::CanIdFilter f;
    f.id = can::frame_id(spec, a, k);
    list.add(f);
  }
  return list;
}
}  // namespace

SyntheticTick::SyntheticTick() noexcept : bus_(clock_) {}

bool SyntheticTick::init(const config::MachineConfig<kJoints>& cfg, double period_s, std::string& error) {
  config::ConfigError err;
  if (!config::build_model_from(cfg, model_, err)) {
    error = err.to_string();
    return false;
  }
  period_s_ = period_s;
  truck::TruckField field = truck::TruckField::kNone;
  if (truck::build_truck(cfg.truck, truck_, &field) != truck::BuildStatus::kOk) {
    error = std::string("truck model: ") + truck::truck_field_key(field);
    return false;
  }
  ecu::ExecutiveConfig<double, kJoints> ecfg = ecu::executive_config_for(model_, cfg.control.kp, cfg.control.kd);
  ecfg.dt_s = period_s;
  ecfg.stability = cfg.stability;
  const ecu::ExecutiveConfigError e = executive_.configure(model_, truck_, ecfg);
  if (e != ecu::ExecutiveConfigError::kOk) {
    error = std::string("executive: ") + ecu::to_string(e);
    return false;
  }
  // Each joint sweeps 40 % of its range around the middle at its own frequency
  // (0.13 .. 0.53 Hz), so the inputs vary on every tick without repeating soon.
  for (std::size_t i = 0; i < static_cast<std::size_t>(kJoints); ++i) {
    const double lo = model_.q_min[i], hi = model_.q_max[i];
    mid_[i] = 0.5 * (lo + hi);
    amplitude_[i] = 0.2 * (hi - lo);
    omega_[i] = kTwoPi * (0.13 + 0.1 * static_cast<double>(i));
  }
  sensor_.emplace(bus_, hal::CanFilterList{});  // the sensor listens to nothing
  ecu_.emplace(bus_, filters_for(Set::Positions::kSpec, addressing_));
  monitor_.emplace(bus_, filters_for(Set::Wrench::kSpec, addressing_));
  for (const hal::InProcessNode* n : {&*sensor_, &*ecu_, &*monitor_}) {
    if (n->attach_status() != hal::CanStatus::kOk) {
      error = std::string("in-process bus: ") + hal::to_string(n->attach_status());
      return false;
    }
  }
  receivers_configured_ = false;  // on the first tick, at the loop's time
  return true;
}

void SyntheticTick::trajectory(double t_s, VecN<double, kJoints>& q, VecN<double, kJoints>& qd,
                               VecN<double, kJoints>& qdd) const noexcept {
  for (int i = 0; i < kJoints; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double s = std::sin(omega_[k] * t_s), c = std::cos(omega_[k] * t_s);
    q[i] = mid_[k] + amplitude_[k] * s;
    qd[i] = amplitude_[k] * omega_[k] * c;
    qdd[i] = -amplitude_[k] * omega_[k] * omega_[k] * s;
  }
}

platform::TickStatus SyntheticTick::tick(std::uint64_t now_us, std::uint64_t deadline_us) noexcept {
  static_cast<void>(deadline_us);
  ++counters_.ticks;
  clock_.now_us_ = now_us;
  if (!receivers_configured_) {
    ecu_rx_.configure(addressing_, can::RxConfig{}, now_us);
    monitor_rx_.configure(addressing_, can::RxConfig{}, now_us);
    receivers_configured_ = true;
  }
  bool degraded = false;
  VecN<double, kJoints> q_true, qd, qdd;
  trajectory(static_cast<double>(tick_index_++) * period_s_, q_true, qd, qdd);

  // Sensor -> bus: this cycle's sample, three frames with one alive counter.
  can::JointPositions<double, kJoints> sent;
  for (int i = 0; i < kJoints; ++i) sent.position_rad_or_m[static_cast<std::size_t>(i)] = q_true[i];
  std::array<can::Frame, Set::Positions::kSpec.frames> pos_frames{};
  if (can::encode_all<Set::Positions>(sent, position_counter_, addressing_, pos_frames) != can::EncodeStatus::kOk) {
    ++counters_.encode_failures;
    degraded = true;
  }
  position_counter_ = can::next_alive_counter(position_counter_);
  for (const can::Frame& f : pos_frames) {
    if (sensor_->send(f) != hal::CanStatus::kOk) ++counters_.send_failures;
  }

  // ECU: read -> decode and check -> dynamics.
  std::size_t n = 0;
  ecu_->receive(rx_frames_, n);
  for (std::size_t i = 0; i < n; ++i) ecu_rx_.dispatch(rx_frames_[i], now_us);
  VecN<double, kJoints> q = q_true;
  exec_in_.fresh = 0;
  if (ecu_rx_.joint_positions().poll(now_us) == can::E2EStatus::kOk) {
    exec_in_.fresh = control::all_joints<kJoints>();
    ++counters_.samples_decoded;
    const auto& got = ecu_rx_.joint_positions().value();
    for (int i = 0; i < kJoints; ++i) {
      q[i] = got.position_rad_or_m[static_cast<std::size_t>(i)];
      if (std::fabs(q[i] - q_true[i]) > 0.5e-6 + 1e-12) {
        ++counters_.position_mismatches;
        degraded = true;
      }
    }
  } else {
    ++counters_.samples_missing;
    degraded = true;
  }
  // The ECU's whole tick: estimator, fault machine, RNE wrench, truck step and
  // stability, envelope-limited reference, control law, saturation.
  static_cast<void>(qd);
  static_cast<void>(qdd);
  exec_in_.now_us = now_us;
  exec_in_.q_measured = q;
  executive_.step(exec_in_, exec_out_);
  const Wrench<double>& cg = exec_out_.cg_wrench;
  checksum_ += exec_out_.command.effort.sum() + cg.force_N.sum() + cg.moment_Nm.sum();

  // ECU -> bus: the CG wrench, two frames; the monitor decodes and compares.
  can::CgWrench<double> wrench;
  for (int i = 0; i < 3; ++i) {
    wrench.force_N[static_cast<std::size_t>(i)] = cg.force_N[i];
    wrench.moment_Nm[static_cast<std::size_t>(i)] = cg.moment_Nm[i];
  }
  std::array<can::Frame, Set::Wrench::kSpec.frames> wrench_frames{};
  const can::EncodeStatus wst = can::encode_all<Set::Wrench>(wrench, wrench_counter_, addressing_, wrench_frames);
  wrench_counter_ = can::next_alive_counter(wrench_counter_);
  const bool wrench_in_range = wst == can::EncodeStatus::kOk;
  if (wst != can::EncodeStatus::kOk && wst != can::EncodeStatus::kSaturated) ++counters_.encode_failures;
  for (const can::Frame& f : wrench_frames) {
    if (ecu_->send(f) != hal::CanStatus::kOk) ++counters_.send_failures;
  }
  monitor_->receive(rx_frames_, n);
  for (std::size_t i = 0; i < n; ++i) monitor_rx_.dispatch(rx_frames_[i], now_us);
  if (monitor_rx_.cg_wrench().poll(now_us) == can::E2EStatus::kOk) {
    ++counters_.wrenches_decoded;
    const auto& got = monitor_rx_.cg_wrench().value();
    for (std::size_t i = 0; i < 3 && wrench_in_range; ++i) {
      if (std::fabs(got.force_N[i] - wrench.force_N[i]) > 1.0 + 1e-9 ||
          std::fabs(got.moment_Nm[i] - wrench.moment_Nm[i]) > 5.0 + 1e-9) {
        ++counters_.wrench_mismatches;
        degraded = true;
      }
    }
  } else {
    degraded = true;
  }
  return degraded ? platform::TickStatus::kDegraded : platform::TickStatus::kOk;
}

}  // namespace boomrt::loopbench
