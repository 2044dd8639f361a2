#pragma once
// BoomCanNode's member definitions (included by boom_can_node.hpp only).
#include <cmath>

#include "boomrt/can/message_codec.hpp"

namespace boomrt::sim {

template <int N>
void BoomCanNode<N>::configure(const can::CanAddressing& a, std::uint64_t command_timeout_us,
                               std::uint64_t now_us) {
  addressing_ = a;
  command_timeout_us_ = command_timeout_us;
  start_us_ = now_us;
  counters_ = BoomNodeCounters{};
  tx_codec_ = can::CodecCounters{};
  rx_codec_ = can::CodecCounters{};
  next_counter_ = 0;
  last_counter_ = 0;
  sent_any_ = false;
  heartbeat_tx_.reset();
  next_heartbeat_us_ = now_us;
  efforts_tx_.reset();
  next_efforts_us_ = now_us;
  flood_counter_ = 0;
  flood_next_frame_ = 0;
  flood_source_ = 0x90;
  while (is_node_address(flood_source_)) ++flood_source_;
  commands_.configure(a, command_timeout_us, now_us);
  in_command_timeout_ = false;
  const can::RxConfig rx;  // core's receive settings for these message classes
  ecu_heartbeat_.configure(a, rx.heartbeat, now_us);
  status_.configure(a, rx.heartbeat, now_us);
  wheels_.configure(a, rx.telemetry, now_us);
  wrench_.configure(a, rx.telemetry, now_us);
  stability_.configure(a, rx.telemetry, now_us);
  envelope_.configure(a, rx.telemetry, now_us);
  payload_.configure(a, rx.heartbeat, now_us);
  tip_status_.configure(a, rx.heartbeat, now_us);
  telemetry_ = EcuTelemetry{};
}

template <int N>
bool BoomCanNode<N>::add_fault(const FaultWindow& w) {
  if (faults_.add(w, N)) return true;
  ++counters_.fault_windows_rejected;
  return false;
}

template <int N>
bool BoomCanNode<N>::set_flood_source_address(std::uint8_t sa) {
  if (is_node_address(sa)) return false;
  flood_source_ = sa;
  return true;
}

template <int N>
void BoomCanNode<N>::publish(std::uint64_t now_us, const VecN<double, N>& q_measured,
                             TxFrames& tx) {
  publish_impl(now_us, q_measured, nullptr, tx);
}

template <int N>
void BoomCanNode<N>::publish(std::uint64_t now_us, const VecN<double, N>& q_measured,
                             const VecN<double, N>& effort_measured, TxFrames& tx) {
  publish_impl(now_us, q_measured, &effort_measured, tx);
}

template <int N>
void BoomCanNode<N>::publish_efforts(std::uint64_t now_us, const VecN<double, N>& effort_measured,
                                     TxFrames& tx) {
  if (now_us < next_efforts_us_) return;
  // Absolute slots: a late period sends one sample and the next stays on the grid.
  while (next_efforts_us_ <= now_us) next_efforts_us_ += kJointEffortsPeriod_us;
  can::JointEfforts<double, N> sample;
  for (int i = 0; i < N; ++i) sample.effort_Nm_or_N[static_cast<std::size_t>(i)] = effort_measured[i];
  std::array<can::Frame, kEffortFrames> frames{};
  const can::EncodeStatus st = efforts_tx_.encode(sample, addressing_, frames);
  can::count(tx_codec_, st);
  if (st != can::EncodeStatus::kOk && st != can::EncodeStatus::kSaturated) {
    ++counters_.effort_encode_refused;  // NaN: no frames, the sequence goes on from here
    return;
  }
  if (st == can::EncodeStatus::kSaturated) ++counters_.effort_encode_saturated;
  for (const can::Frame& f : frames) {
    push(tx, f);
    ++counters_.effort_frames_sent;
  }
  ++counters_.effort_samples_sent;
}

template <int N>
void BoomCanNode<N>::publish_impl(std::uint64_t now_us, const VecN<double, N>& q_measured,
                                  const VecN<double, N>* effort_measured, TxFrames& tx) {
  tx.count = 0;
  ++counters_.periods;
  note_command_timeout(now_us);
  if (fault_active(FaultKind::kSensorSilence, now_us)) {
    ++counters_.silent_periods;
    return;
  }

  can::JointPositions<double, N> sample;
  for (int i = 0; i < N; ++i) sample.position_rad_or_m[static_cast<std::size_t>(i)] = q_measured[i];
  bool faulted = false;
  for (std::size_t i = 0; i < faults_.size(); ++i) {  // every active angle jump, any joint
    const FaultWindow& w = faults_[i];
    if (w.kind == FaultKind::kAngleJump && w.active(now_us)) {
      sample.position_rad_or_m[static_cast<std::size_t>(w.joint)] += w.magnitude;
      faulted = true;
    }
  }
  std::uint8_t counter = next_counter_;
  if (sent_any_ && fault_active(FaultKind::kFrozenCounter, now_us)) {
    counter = last_counter_;
    faulted = true;
  } else if (const FaultWindow* jump = faults_.active(FaultKind::kCounterJump, now_us)) {
    counter = static_cast<std::uint8_t>((counter + static_cast<unsigned>(fault_count(*jump))) %
                                        can::kE2eCounterModulus);
    faulted = true;
  }
  const bool corrupt = fault_active(FaultKind::kCrcCorruption, now_us);

  std::array<can::Frame, kPositionFrames> frames{};
  const can::EncodeStatus st =
      can::encode_all<typename Set::Positions>(sample, counter, addressing_, frames);
  can::count(tx_codec_, st);
  if (st == can::EncodeStatus::kOk || st == can::EncodeStatus::kSaturated) {
    if (st == can::EncodeStatus::kSaturated) ++counters_.encode_saturated;
    for (unsigned k = 0; k < kPositionFrames; ++k) {
      can::Frame f = frames[k];
      if (corrupt) {  // the sender's CRC unit fails: one bit of the CRC byte flips
        f.data[can::kE2eCrcByte] = static_cast<std::uint8_t>(f.data[can::kE2eCrcByte] ^ 0x01U);
      }
      push(tx, f);
      ++counters_.position_frames_sent;
    }
    ++counters_.position_samples_sent;
    if (faulted || corrupt) ++counters_.faulted_samples;
    last_counter_ = counter;
    next_counter_ = can::next_alive_counter(counter);
    sent_any_ = true;
  } else {
    ++counters_.encode_refused;  // NaN: no frames, the sequence goes on from here
  }

  if (effort_measured != nullptr) publish_efforts(now_us, *effort_measured, tx);

  if (now_us >= next_heartbeat_us_) {
    can::Heartbeat hb;
    hb.state = can::NodeState::kOperational;
    hb.uptime_ms = static_cast<std::uint32_t>((now_us - start_us_) / 1000U);  // wraps like the wire
    std::array<can::Frame, 1> f{};
    const can::EncodeStatus hs = heartbeat_tx_.encode(hb, addressing_, f);
    if (hs == can::EncodeStatus::kOk || hs == can::EncodeStatus::kSaturated) {
      push(tx, f[0]);
      ++counters_.heartbeats_sent;
    }
    // Absolute slots: a late period sends one heartbeat and the next stays on the grid.
    while (next_heartbeat_us_ <= now_us) next_heartbeat_us_ += kBoomHeartbeatPeriod_us;
  }
}

template <int N>
void BoomCanNode<N>::flood_frames(std::uint64_t now_us, TxFrames& tx) {
  tx.count = 0;
  const FaultWindow* w = faults_.active(FaultKind::kCommandFlood, now_us);
  if (w == nullptr) return;
  can::CanAddressing foreign = addressing_;
  foreign.ecu_source_address = flood_source_;  // JointCommands' sender is "the ECU"
  can::JointCommands<double, N> cmd;
  cmd.mode = can::CommandMode::kEffort;
  for (auto& e : cmd.effort_Nm_or_N) e = 5000.0;  // a drive command nobody may obey
  const int frames = fault_count(*w);
  for (int i = 0; i < frames; ++i) {
    can::Frame f;
    const can::EncodeStatus st = can::encode<typename Set::Commands>(cmd, flood_next_frame_,
                                                                     flood_counter_, foreign, f);
    if (st != can::EncodeStatus::kOk) break;
    push(tx, f);
    ++counters_.flood_frames_sent;
    if (++flood_next_frame_ == kCommandFrames) {
      flood_next_frame_ = 0;
      flood_counter_ = can::next_alive_counter(flood_counter_);
    }
  }
}

template <int N>
void BoomCanNode<N>::receive(const can::Frame& f, std::uint64_t now_us) {
  ++counters_.frames_received;
  if (f.error() || f.remote() || !f.extended() || (f.id & ~can::kIdMask29) != 0) {
    ++counters_.not_boomrt;
    return;
  }
  const can::J1939Id id = can::parse_id(f.id);
  if (!can::is_proprietary_b(id)) {
    ++counters_.not_boomrt;
    return;
  }
  const can::MessageKind kind = can::message_kind<N>(id.pdu_specific());
  const bool from_ecu = id.source_address == addressing_.ecu_source_address;
  switch (kind) {
    case can::MessageKind::kJointPositions:
    case can::MessageKind::kJointEfforts:
    case can::MessageKind::kBoomHeartbeat:
      if (id.source_address == addressing_.boom_sensor_source_address) {
        ++counters_.own_frames;
      } else {
        ++counters_.foreign_source;
      }
      return;
    case can::MessageKind::kJointCommands:
      if (!from_ecu) {
        ++counters_.foreign_source;
        ++counters_.command_foreign_source;
        return;
      }
      commands_.receive(f, now_us, counters_);
      return;
    case can::MessageKind::kEcuHeartbeat:
    case can::MessageKind::kControllerStatus:
    case can::MessageKind::kWheelLoads:
    case can::MessageKind::kCgWrench:
    case can::MessageKind::kStability:
    case can::MessageKind::kEnvelopeStatus:
    case can::MessageKind::kPayloadEstimate:
    case can::MessageKind::kTipStatus:
      if (!from_ecu) {
        ++counters_.foreign_source;
        return;
      }
      break;
    case can::MessageKind::kNone:
      ++counters_.not_boomrt;
      return;
    default:  // boomrt messages for other nodes (SetPoint), and any core adds later
      ++counters_.not_for_boom;
      return;
  }
  switch (kind) {
    case can::MessageKind::kEcuHeartbeat:
      receive_telemetry(ecu_heartbeat_, telemetry_.ecu_heartbeat, f, now_us);
      break;
    case can::MessageKind::kControllerStatus:
      receive_telemetry(status_, telemetry_.controller_status, f, now_us);
      break;
    case can::MessageKind::kWheelLoads:
      receive_telemetry(wheels_, telemetry_.wheel_loads, f, now_us);
      break;
    case can::MessageKind::kCgWrench:
      receive_telemetry(wrench_, telemetry_.cg_wrench, f, now_us);
      break;
    case can::MessageKind::kStability:
      receive_telemetry(stability_, telemetry_.stability, f, now_us);
      break;
    case can::MessageKind::kEnvelopeStatus:
      receive_telemetry(envelope_, telemetry_.envelope_status, f, now_us);
      break;
    case can::MessageKind::kPayloadEstimate:
      receive_telemetry(payload_, telemetry_.payload_estimate, f, now_us);
      break;
    case can::MessageKind::kTipStatus:
      receive_telemetry(tip_status_, telemetry_.tip_status, f, now_us);
      break;
    default:
      break;
  }
}

template <int N>
template <class Slot, class V>
void BoomCanNode<N>::receive_telemetry(Slot& slot, Received<V>& into, const can::Frame& f,
                                       std::uint64_t now_us) {
  can::DecodeStatus ds = can::DecodeStatus::kWrongId;
  can::FrameInfo info;
  bool complete = false;
  const can::E2EStatus st = slot.receive(f, addressing_, now_us, rx_codec_, ds, info, complete);
  if (!can::usable(st)) {
    ++counters_.telemetry_rejected;
    return;
  }
  ++counters_.telemetry_frames_ok;
  if (complete) {
    into.value = slot.value();
    into.has = true;
    into.time_us = slot.value_time_us();
  }
}

template <int N>
bool BoomCanNode<N>::command_timed_out(std::uint64_t now_us) const {
  const std::uint64_t since = commands_.has_value() ? commands_.value_time_us() : start_us_;
  if (now_us < since) return false;
  return now_us - since >= command_timeout_us_;
}

template <int N>
ActuatorCommand<N> BoomCanNode<N>::command(std::uint64_t now_us) const {
  if (!commands_.has_value() || command_timed_out(now_us)) {
    ActuatorCommand<N> hold;
    hold.mode = ActuatorMode::kHold;  // load-holding valves lock; efforts ignored
    return hold;
  }
  return commands_.command();
}

template <int N>
void BoomCanNode<N>::note_command_timeout(std::uint64_t now_us) {
  if (command_timed_out(now_us)) {
    ++counters_.command_timeout_periods;
    if (!in_command_timeout_) ++counters_.command_timeouts;
    in_command_timeout_ = true;
  } else {
    in_command_timeout_ = false;
  }
}

}  // namespace boomrt::sim
