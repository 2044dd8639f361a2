#include "synthetic_tick.hpp"

#include <time.h>

#include <limits>

#include <cmath>

#include "boomrt/can/ssi2.hpp"
#include "boomrt/hal/message_filters.hpp"
#include "boomrt/machine_file/executive_config.hpp"
#include "boomrt/machine_file/tilt_sensor_config.hpp"
#include "boomrt/truck/build_truck.hpp"

namespace boomrt::loopbench {

namespace {
constexpr double kTwoPi = 6.283185307179586;
constexpr std::uint64_t kSetPointPeriodUs = 100000;  // the operator console's 10 Hz
constexpr std::uint64_t kNewTargetEvery = 50;        // set-point samples: a new target every 5 s
constexpr std::uint64_t kNewTargetEveryBusy = 15;    // setpoints, mixed: every 1.5 s, mid-move
// faults, mixed: the sensor withholds kWithheldTicks samples every kWithholdEvery ticks,
// from kFirstWithheldTick (longer than the fault machine's input age: HOLD; longer
// than the estimator's re-acquisition gap: joints re-seeded).
constexpr std::uint64_t kWithholdEvery = 2000;
constexpr std::uint64_t kWithheldTicks = 25;
constexpr std::uint64_t kFirstWithheldTick = 500;

std::uint64_t monotonic_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1000000000U + static_cast<std::uint64_t>(ts.tv_nsec);
}

// The monitor's filter: the CG wrench's frames, exact id and DLC.
hal::CanFilterList wrench_filters(const can::CanAddressing& a) {
  hal::CanFilterList list;
  for (unsigned k = 0; k < SyntheticTick::Set::Wrench::kSpec.frames; ++k) {
    list.add_exact(can::frame_id(SyntheticTick::Set::Wrench::kSpec, a, k), true, can::kE2eDlc);
  }
  return list;
}

hal::CanFilterList ecu_filters(const can::CanAddressing& a, const ecu::TiltSensorSetup& tilt) {
  hal::EcuReceiveConfig c;
  c.addressing = a;
  c.tilt_sensor = tilt.present;
  c.tilt_source_address = tilt.receiver.source_address;
  hal::CanFilterList list;
  static_cast<void>(hal::ecu_receive_filters<double, SyntheticTick::kJoints>(c, list));  // 15 of 32 entries
  return list;
}
}  // namespace

SyntheticTick::SyntheticTick() noexcept : bus_(clock_) {}

bool SyntheticTick::init(const config::MachineConfig<kJoints>& cfg, double period_s, std::string& error,
                         Workload workload) {
  workload_ = workload;
  for (platform::DurationHistogram& h : compute_by_path_) h.reset();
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
  config_ = config::executive_config_from(cfg, model_, period_s);
  tilt_ = config::tilt_sensor_setup_from(cfg.tilt);
  if (!node_.set_tilt_sensor(tilt_)) {
    error = "sensors.tilt: tilt sensor configuration refused";
    return false;
  }
  // The synthetic boom follows its own sweep, not the commands: tracking and
  // saturation supervision would judge a plant that is not there (and HOLD the loop
  // the benchmark measures). Every other check stays on.
  config_.supervision.tracking_error_max.setConstant(std::numeric_limits<double>::infinity());
  config_.supervision.saturation_time_s = 1e9;
  // Nor does it send JointEfforts: with nothing to weigh the payload with, estimation
  // would hold the boom on its valves for the whole run.
  config_.payload.estimate = false;
  // Each joint sweeps 40 % of its range around the middle at its own frequency
  // (0.13 .. 0.53 Hz), so the inputs vary on every tick without repeating soon.
  for (std::size_t i = 0; i < static_cast<std::size_t>(kJoints); ++i) {
    const double lo = model_.q_min[i], hi = model_.q_max[i];
    mid_[i] = 0.5 * (lo + hi);
    amplitude_[i] = 0.2 * (hi - lo);
    omega_[i] = kTwoPi * (0.13 + 0.1 * static_cast<double>(i));
  }
  sensor_.emplace(bus_, hal::CanFilterList{});    // the sensor listens to nothing
  operator_.emplace(bus_, hal::CanFilterList{});  // nor does the operator console here
  ecu_.emplace(bus_, ecu_filters(addressing_, tilt_));
  monitor_.emplace(bus_, wrench_filters(addressing_));
  for (const hal::InProcessNode* n : {&*sensor_, &*operator_, &*ecu_, &*monitor_}) {
    if (n->attach_status() != hal::CanStatus::kOk) {
      error = std::string("in-process bus: ") + hal::to_string(n->attach_status());
      return false;
    }
  }
  node_configured_ = false;  // on the first tick, at the loop's time
  return true;
}

void SyntheticTick::trajectory(double t_s, VecN<double, kJoints>& q) const noexcept {
  for (int i = 0; i < kJoints; ++i) {
    const auto k = static_cast<std::size_t>(i);
    q[i] = mid_[k] + amplitude_[k] * std::sin(omega_[k] * t_s);
  }
}

void SyntheticTick::prepare(std::uint64_t release_us) noexcept {
  if (!node_configured_) return;
  shadow_ = node_;
  // Last period's positions once more, with the alive counter the coming sample will
  // carry: the copy encodes, decodes and checks them and steps on a fresh sample,
  // the path the real tick takes at the release.
  std::array<can::Frame, Set::Positions::kSpec.frames> frames{};
  if (can::encode_all<Set::Positions>(last_sent_, position_counter_, addressing_, frames) == can::EncodeStatus::kOk) {
    for (const can::Frame& f : frames) shadow_.receive(f, release_us);
  }
  shadow_.step(release_us, 0, shadow_tx_);
}

void SyntheticTick::on_overrun(std::uint32_t skipped_deadlines, std::uint64_t now_us) noexcept {
  static_cast<void>(now_us);
  pending_overruns_ += skipped_deadlines;  // the ECU's fault machine sees them, as in boomrt-ecu
}

platform::TickStatus SyntheticTick::tick(std::uint64_t now_us, std::uint64_t deadline_us) noexcept {
  static_cast<void>(deadline_us);
  const std::uint64_t start_ns = monotonic_ns();
  ++counters_.ticks;
  clock_.now_us_ = now_us;
  if (!node_configured_) {
    if (node_.configure(model_, truck_, config_, addressing_, now_us) != ecu::ExecutiveConfigError::kOk) {
      return platform::TickStatus::kError;
    }
    monitor_rx_.configure(addressing_, can::RxConfig{}, now_us);
    next_set_point_us_ = now_us;
    next_tilt_us_ = now_us;
    node_configured_ = true;
  }
  bool degraded = false;
  VecN<double, kJoints> q_true;
  const std::uint64_t index = tick_index_++;
  trajectory(static_cast<double>(index) * period_s_, q_true);
  const bool faults = workload_ == Workload::kFaults || workload_ == Workload::kMixed;
  const bool withheld = faults && index >= kFirstWithheldTick &&
                        (index - kFirstWithheldTick) % kWithholdEvery < kWithheldTicks;

  // Sensor -> bus: this cycle's sample, three frames with one alive counter.
  can::JointPositions<double, kJoints> sent;
  for (int i = 0; i < kJoints; ++i) sent.position_rad_or_m[static_cast<std::size_t>(i)] = q_true[i];
  std::array<can::Frame, Set::Positions::kSpec.frames> pos_frames{};
  if (can::encode_all<Set::Positions>(sent, position_counter_, addressing_, pos_frames) != can::EncodeStatus::kOk) {
    ++counters_.encode_failures;
    degraded = true;
  }
  // A withheld sample is not sent at all: the sensor's counter resumes where it paused.
  if (!withheld) position_counter_ = can::next_alive_counter(position_counter_);
  last_sent_ = sent;
  for (const can::Frame& f : pos_frames) {
    if (withheld) break;
    if (sensor_->send(f) != hal::CanStatus::kOk) ++counters_.send_failures;
  }
  counters_.samples_withheld += static_cast<std::uint64_t>(withheld);

  // Operator -> bus at 10 Hz: the middle of the range, then 30 % of the way to either end.
  if (now_us >= next_set_point_us_) {
    next_set_point_us_ += kSetPointPeriodUs;
    const bool busy = workload_ == Workload::kSetPoints || workload_ == Workload::kMixed;
    if (counters_.set_points_sent % (busy ? kNewTargetEveryBusy : kNewTargetEvery) == 0) ++set_point_sequence_;
    can::SetPoint<double, kJoints> sp;
    const double side = (set_point_sequence_ % 2U) != 0U ? 0.3 : -0.3;
    for (std::size_t i = 0; i < static_cast<std::size_t>(kJoints); ++i) {
      sp.position_rad_or_m[i] = mid_[i] + side * amplitude_[i];
    }
    sp.move_time_s = 4.0;
    sp.sequence = set_point_sequence_;
    std::array<can::Frame, Set::SetPoint::kSpec.frames> sp_frames{};
    if (can::encode_all<Set::SetPoint>(sp, set_point_counter_, addressing_, sp_frames) != can::EncodeStatus::kOk) {
      ++counters_.encode_failures;
    }
    set_point_counter_ = can::next_alive_counter(set_point_counter_);
    for (const can::Frame& f : sp_frames) {
      if (operator_->send(f) != hal::CanStatus::kOk) ++counters_.send_failures;
    }
    ++counters_.set_points_sent;
  }

  // Tilt sensor -> bus at 100 Hz: a 2 deg side slope, the truck level lengthwise.
  if (tilt_.present && now_us >= next_tilt_us_) {
    while (next_tilt_us_ <= now_us) next_tilt_us_ += can::kSsi2Period_us;  // absolute slots, no burst
    can::SlopeSensor2 v;
    v.roll_rad = 2.0 * can::ssi2::kRadPerDeg;
    v.pitch_rad = 0.0;
    v.pitch_figure_of_merit = can::FigureOfMerit::kFullyFunctional;
    v.roll_figure_of_merit = can::FigureOfMerit::kFullyFunctional;
    can::Frame f;
    if (can::encode_ssi2(v, tilt_.receiver.source_address, can::kSsi2DefaultPriority, f) != can::EncodeStatus::kOk) {
      ++counters_.encode_failures;
    } else if (sensor_->send(f) != hal::CanStatus::kOk) {
      ++counters_.send_failures;
    }
  }

  // ECU: read -> EcuNode (decode and check, the executive's tick, encode) -> write.
  std::size_t n = 0;
  ecu_->receive(rx_frames_, n);
  for (std::size_t i = 0; i < n; ++i) node_.receive(rx_frames_[i], now_us);
  node_.step(now_us, pending_overruns_, tx_);
  pending_overruns_ = 0;
  for (std::size_t i = 0; i < tx_.count; ++i) {
    if (ecu_->send(tx_.frames[i]) != hal::CanStatus::kOk) ++counters_.send_failures;
  }
  const ecu::TickInput<double, kJoints>& in = node_.input();
  if (in.fresh != 0U) {
    ++counters_.samples_decoded;
    for (int i = 0; i < kJoints; ++i) {
      if (std::fabs(in.q_measured[i] - q_true[i]) > 0.5e-6 + 1e-12) {
        ++counters_.position_mismatches;
        degraded = true;
      }
    }
  } else if (!withheld) {
    ++counters_.samples_missing;
    degraded = true;
  }
  const ecu::TickOutput<double, kJoints>& out = node_.output();
  const Wrench<double>& cg = out.cg_wrench;
  checksum_ += out.command.effort.sum() + cg.force_N.sum() + cg.moment_Nm.sum();
  for (int i = 0; i < 3; ++i) {
    wrench_sent_.force_N[static_cast<std::size_t>(i)] = cg.force_N[i];
    wrench_sent_.moment_Nm[static_cast<std::size_t>(i)] = cg.moment_Nm[i];
  }

  // Monitor: decodes the CG wrench (sent at 100 Hz) and compares it with this tick's.
  monitor_->receive(rx_frames_, n);
  for (std::size_t i = 0; i < n; ++i) monitor_rx_.dispatch(rx_frames_[i], now_us);
  if (monitor_rx_.cg_wrench().poll(now_us) == can::E2EStatus::kOk) {
    ++counters_.wrenches_decoded;
    const auto& got = monitor_rx_.cg_wrench().value();
    bool in_range = true;  // not clamped on the wire
    for (std::size_t i = 0; i < 3; ++i) {
      in_range = in_range && std::fabs(wrench_sent_.force_N[i]) < 65534.0 &&
                 std::fabs(wrench_sent_.moment_Nm[i]) < 327670.0;
    }
    for (std::size_t i = 0; i < 3 && in_range; ++i) {
      if (std::fabs(got.force_N[i] - wrench_sent_.force_N[i]) > 1.0 + 1e-9 ||
          std::fabs(got.moment_Nm[i] - wrench_sent_.moment_Nm[i]) > 5.0 + 1e-9) {
        ++counters_.wrench_mismatches;
        degraded = true;
      }
    }
  }
  compute_by_path_[static_cast<std::size_t>(ecu::tick_path_class(node_.paths()))].record(monotonic_ns() - start_ns);
  return degraded ? platform::TickStatus::kDegraded : platform::TickStatus::kOk;
}

}  // namespace boomrt::loopbench
