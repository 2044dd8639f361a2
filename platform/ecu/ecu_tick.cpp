#include "ecu_tick.hpp"

namespace boomrt::ecu {

// ---------------------------------------------------------------------------
// The executive plugs in here: replace EcuExecutive and this function by the
// core executive's step(inputs, outputs). Everything around it (CAN read and
// write, timing, statistics, RT set-up) stays.
// ---------------------------------------------------------------------------
platform::TickStatus executive_step(EcuExecutive& ex, const EcuInputs& in, EcuOutputs& out) noexcept {
  out = EcuOutputs{};
  if (!ex.started) {
    ex.started = true;
    ex.start_us = in.now_us;
  }
  if (in.now_us - ex.last_heartbeat_us >= 100'000) {  // 10 Hz
    ex.last_heartbeat_us = in.now_us;
    out.send_heartbeat = true;
    out.heartbeat.state = can::NodeState::kInit;  // the placeholder never leaves INIT
    out.heartbeat.uptime_ms = static_cast<std::uint32_t>((in.now_us - ex.start_us) / 1000);
    out.send_status = true;
    out.status.mode = can::ControllerMode::kInit;
    out.status.overrun_count = in.overruns_total;
  }
  if (in.have_positions && in.now_us - ex.last_wrench_us >= 10'000) {  // 100 Hz telemetry
    ex.last_wrench_us = in.now_us;
    gravity_torques(ex.model, ex.data, in.q);
    const Wrench<double> cg = cg_wrench(ex.model, mount_wrench(ex.data));
    for (int i = 0; i < 3; ++i) {
      out.cg_wrench.force_N[static_cast<std::size_t>(i)] = cg.force_N[i];
      out.cg_wrench.moment_Nm[static_cast<std::size_t>(i)] = cg.moment_Nm[i];
    }
    out.send_cg_wrench = true;
  }
  return in.positions_timed_out ? platform::TickStatus::kDegraded : platform::TickStatus::kOk;
}

EcuTick::EcuTick(hal::CanBus& bus, EcuExecutive& executive, const can::CanAddressing& addressing,
                 std::uint64_t now_us) noexcept
    : bus_(bus), executive_(executive), addressing_(addressing) {
  rx_.configure(addressing_, can::RxConfig{}, now_us);
}

void EcuTick::on_overrun(std::uint32_t skipped_deadlines, std::uint64_t now_us) noexcept {
  static_cast<void>(now_us);
  pending_overruns_ += skipped_deadlines;
  overruns_total_ += skipped_deadlines;  // wraps like the CAN signal
}

platform::TickStatus EcuTick::tick(std::uint64_t now_us, std::uint64_t deadline_us) noexcept {
  // read
  std::size_t n = 0;
  const hal::CanStatus st = bus_.receive(frames_, n);
  if (st != hal::CanStatus::kOk) ++counters_.receive_errors;
  counters_.frames_received += n;
  for (std::size_t i = 0; i < n; ++i) rx_.dispatch(frames_[i], now_us);
  const can::E2EStatus pos = rx_.joint_positions().poll(now_us);
  inputs_.now_us = now_us;
  inputs_.deadline_us = deadline_us;
  inputs_.positions_fresh = pos == can::E2EStatus::kOk;
  inputs_.positions_timed_out = pos == can::E2EStatus::kTimeout;
  if (inputs_.positions_timed_out) ++counters_.stale_periods;
  inputs_.have_positions = rx_.joint_positions().has_value();
  if (inputs_.positions_fresh) {
    const auto& v = rx_.joint_positions().value();
    for (int i = 0; i < kJoints; ++i) inputs_.q[i] = v.position_rad_or_m[static_cast<std::size_t>(i)];
  }
  inputs_.overruns_since_last = pending_overruns_;
  inputs_.overruns_total = overruns_total_;
  pending_overruns_ = 0;

  // update
  const platform::TickStatus status = executive_step(executive_, inputs_, outputs_);

  // write
  write(outputs_);
  return status;
}

void EcuTick::write(const EcuOutputs& out) noexcept {
  auto send_all = [this](const auto& frames) {
    for (const can::Frame& f : frames) {
      if (bus_.send(f) != hal::CanStatus::kOk) ++counters_.send_errors;
    }
  };
  auto usable = [](can::EncodeStatus s) { return s == can::EncodeStatus::kOk || s == can::EncodeStatus::kSaturated; };
  if (out.send_joint_commands) {
    std::array<can::Frame, Set::Commands::kSpec.frames> f{};
    if (usable(can::encode_all<Set::Commands>(out.joint_commands, command_counter_, addressing_, f))) {
      send_all(f);
    } else {
      ++counters_.encode_errors;
    }
    command_counter_ = can::next_alive_counter(command_counter_);
  }
  if (out.send_cg_wrench) {
    std::array<can::Frame, Set::Wrench::kSpec.frames> f{};
    if (usable(can::encode_all<Set::Wrench>(out.cg_wrench, wrench_counter_, addressing_, f))) {
      send_all(f);
    } else {
      ++counters_.encode_errors;
    }
    wrench_counter_ = can::next_alive_counter(wrench_counter_);
  }
  if (out.send_heartbeat) {
    std::array<can::Frame, 1> f{};
    if (usable(can::encode_all<Set::EcuHeartbeat>(out.heartbeat, heartbeat_counter_, addressing_, f))) {
      send_all(f);
    } else {
      ++counters_.encode_errors;
    }
    heartbeat_counter_ = can::next_alive_counter(heartbeat_counter_);
  }
  if (out.send_status) {
    std::array<can::Frame, 1> f{};
    if (usable(can::encode_all<Set::Status>(out.status, status_counter_, addressing_, f))) {
      send_all(f);
    } else {
      ++counters_.encode_errors;
    }
    status_counter_ = can::next_alive_counter(status_counter_);
  }
}

}  // namespace boomrt::ecu
