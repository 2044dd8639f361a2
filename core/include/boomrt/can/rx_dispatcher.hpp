#pragma once
// Routes every received frame by identifier to its message's decoder and E2E
// receivers, keeps the last complete value of each message, and counts what is
// not boomrt's. Fixed size, no heap; one instance per receiving node.
#include <cstdint>

#include "boomrt/can/message_set.hpp"
#include "boomrt/can/message_slot.hpp"
#include "boomrt/can/message_tx.hpp"

namespace boomrt::can {

// Receiver settings per class of message.
struct RxConfig {
  E2EReceiverConfig control{2, 10000};      // joint positions, joint commands (1 kHz)
  E2EReceiverConfig telemetry{2, 50000};    // wheel loads, CG wrench, stability, joint efforts (100 Hz)
  E2EReceiverConfig heartbeat{2, 300000};   // heartbeats, controller status, payload, tip status (10 Hz)
  E2EReceiverConfig operator_command{2, 300000};  // set points, tip set points (10 Hz)
};

struct DispatchCounters {
  std::uint32_t frames = 0;            // every frame passed to dispatch()
  std::uint32_t routed = 0;            // reached a boomrt message's receiver
  std::uint32_t standard_id = 0;       // 11-bit frames: not boomrt's
  std::uint32_t remote = 0;            // RTR frames: boomrt sends none
  std::uint32_t error_frames = 0;      // controller error frames
  std::uint32_t foreign_pgn = 0;       // 29-bit, not a proprietary-B PGN
  std::uint32_t foreign_source = 0;    // a boomrt group extension from another source address
  std::uint32_t unknown_group = 0;     // proprietary-B from our nodes, unused group extension
};

struct DispatchResult {
  MessageKind kind = MessageKind::kNone;
  std::uint8_t frame_index = 0;
  DecodeStatus decode = DecodeStatus::kWrongId;
  E2EStatus e2e = E2EStatus::kBadCrc;
  bool sample_complete = false;  // the message's value was updated by this frame
};

template <typename S, int N>
class RxDispatcher {
 public:
  using Set = MessageSet<S, N>;

  void configure(const CanAddressing& addressing, const RxConfig& config, std::uint64_t now_us) {
    addressing_ = addressing;
    ecu_heartbeat_.configure(addressing, config.heartbeat, now_us);
    boom_heartbeat_.configure(addressing, config.heartbeat, now_us);
    status_.configure(addressing, config.heartbeat, now_us);
    positions_.configure(addressing, config.control, now_us);
    commands_.configure(addressing, config.control, now_us);
    wheels_.configure(addressing, config.telemetry, now_us);
    wrench_.configure(addressing, config.telemetry, now_us);
    stability_.configure(addressing, config.telemetry, now_us);
    envelope_.configure(addressing, config.telemetry, now_us);
    set_point_.configure(addressing, config.operator_command, now_us);
    efforts_.configure(addressing, config.telemetry, now_us);
    payload_.configure(addressing, config.heartbeat, now_us);  // 10 Hz, like the status
    tip_set_point_.configure(addressing, config.operator_command, now_us);
    tip_status_.configure(addressing, config.heartbeat, now_us);  // 10 Hz, like the status
  }

  DispatchResult dispatch(const Frame& f, std::uint64_t now_us) {
    ++counters_.frames;
    DispatchResult r;
    if (f.error()) {
      ++counters_.error_frames;
      return r;
    }
    if (f.remote()) {
      ++counters_.remote;
      return r;
    }
    if (!f.extended()) {
      ++counters_.standard_id;
      return r;
    }
    const J1939Id id = parse_id(f.id);
    if (!is_proprietary_b(id) || (f.id & ~kIdMask29) != 0) {
      ++counters_.foreign_pgn;
      return r;
    }
    r.kind = message_kind<N>(id.pdu_specific());
    switch (r.kind) {
      case MessageKind::kEcuHeartbeat: return route(ecu_heartbeat_, f, now_us, r);
      case MessageKind::kBoomHeartbeat: return route(boom_heartbeat_, f, now_us, r);
      case MessageKind::kControllerStatus: return route(status_, f, now_us, r);
      case MessageKind::kJointPositions: return route(positions_, f, now_us, r);
      case MessageKind::kJointCommands: return route(commands_, f, now_us, r);
      case MessageKind::kWheelLoads: return route(wheels_, f, now_us, r);
      case MessageKind::kCgWrench: return route(wrench_, f, now_us, r);
      case MessageKind::kStability: return route(stability_, f, now_us, r);
      case MessageKind::kEnvelopeStatus: return route(envelope_, f, now_us, r);
      case MessageKind::kSetPoint: return route(set_point_, f, now_us, r);
      case MessageKind::kJointEfforts: return route(efforts_, f, now_us, r);
      case MessageKind::kPayloadEstimate: return route(payload_, f, now_us, r);
      case MessageKind::kTipSetPoint: return route(tip_set_point_, f, now_us, r);
      case MessageKind::kTipStatus: return route(tip_status_, f, now_us, r);
      case MessageKind::kNone: break;
    }
    if (id.source_address == addressing_.ecu_source_address ||
        id.source_address == addressing_.boom_sensor_source_address ||
        id.source_address == addressing_.operator_source_address) {
      ++counters_.unknown_group;
    } else {
      ++counters_.foreign_source;
    }
    return r;
  }

  MessageSlot<typename Set::EcuHeartbeat>& ecu_heartbeat() { return ecu_heartbeat_; }
  MessageSlot<typename Set::BoomHeartbeat>& boom_heartbeat() { return boom_heartbeat_; }
  MessageSlot<typename Set::Status>& controller_status() { return status_; }
  MessageSlot<typename Set::Positions>& joint_positions() { return positions_; }
  MessageSlot<typename Set::Commands>& joint_commands() { return commands_; }
  MessageSlot<typename Set::Wheels>& wheel_loads() { return wheels_; }
  MessageSlot<typename Set::Wrench>& cg_wrench() { return wrench_; }
  MessageSlot<typename Set::Stability>& stability() { return stability_; }
  MessageSlot<typename Set::Envelope>& envelope_status() { return envelope_; }
  MessageSlot<typename Set::SetPoint>& set_point() { return set_point_; }
  MessageSlot<typename Set::Efforts>& joint_efforts() { return efforts_; }
  MessageSlot<typename Set::Payload>& payload_estimate() { return payload_; }
  MessageSlot<typename Set::TipSetPoint>& tip_set_point() { return tip_set_point_; }
  MessageSlot<typename Set::TipStatus>& tip_status() { return tip_status_; }
  const MessageSlot<typename Set::EcuHeartbeat>& ecu_heartbeat() const { return ecu_heartbeat_; }
  const MessageSlot<typename Set::BoomHeartbeat>& boom_heartbeat() const { return boom_heartbeat_; }
  const MessageSlot<typename Set::Status>& controller_status() const { return status_; }
  const MessageSlot<typename Set::Positions>& joint_positions() const { return positions_; }
  const MessageSlot<typename Set::Commands>& joint_commands() const { return commands_; }
  const MessageSlot<typename Set::Wheels>& wheel_loads() const { return wheels_; }
  const MessageSlot<typename Set::Wrench>& cg_wrench() const { return wrench_; }
  const MessageSlot<typename Set::Stability>& stability() const { return stability_; }
  const MessageSlot<typename Set::Envelope>& envelope_status() const { return envelope_; }
  const MessageSlot<typename Set::SetPoint>& set_point() const { return set_point_; }
  const MessageSlot<typename Set::Efforts>& joint_efforts() const { return efforts_; }
  const MessageSlot<typename Set::Payload>& payload_estimate() const { return payload_; }
  const MessageSlot<typename Set::TipSetPoint>& tip_set_point() const { return tip_set_point_; }
  const MessageSlot<typename Set::TipStatus>& tip_status() const { return tip_status_; }

  const DispatchCounters& counters() const { return counters_; }
  const CodecCounters& codec_counters() const { return codec_; }
  const CanAddressing& addressing() const { return addressing_; }

 private:
  template <class Slot>
  DispatchResult route(Slot& slot, const Frame& f, std::uint64_t now_us, DispatchResult r) {
    using M = typename Slot::Message;
    if (parse_id(f.id).source_address != source_address(addressing_, M::kSpec.sender)) {
      ++counters_.foreign_source;  // our group extension, someone else's address
      r.kind = MessageKind::kNone;
      return r;
    }
    ++counters_.routed;
    FrameInfo info;
    r.e2e = slot.receive(f, addressing_, now_us, codec_, r.decode, info, r.sample_complete);
    r.frame_index = info.frame_index;
    return r;
  }

  CanAddressing addressing_{};
  DispatchCounters counters_{};
  CodecCounters codec_{};
  MessageSlot<typename Set::EcuHeartbeat> ecu_heartbeat_{};
  MessageSlot<typename Set::BoomHeartbeat> boom_heartbeat_{};
  MessageSlot<typename Set::Status> status_{};
  MessageSlot<typename Set::Positions> positions_{};
  MessageSlot<typename Set::Commands> commands_{};
  MessageSlot<typename Set::Wheels> wheels_{};
  MessageSlot<typename Set::Wrench> wrench_{};
  MessageSlot<typename Set::Stability> stability_{};
  MessageSlot<typename Set::Envelope> envelope_{};
  MessageSlot<typename Set::SetPoint> set_point_{};
  MessageSlot<typename Set::Efforts> efforts_{};
  MessageSlot<typename Set::Payload> payload_{};
  MessageSlot<typename Set::TipSetPoint> tip_set_point_{};
  MessageSlot<typename Set::TipStatus> tip_status_{};
};

// The shipped booms' dispatchers; src/can defines them (EXTERN empty).
#define BOOMRT_SHIPPED_RX_DISPATCHERS(EXTERN)  \
  EXTERN template class RxDispatcher<double, 4>; \
  EXTERN template class RxDispatcher<double, 5>; \
  EXTERN template class RxDispatcher<float, 4>;  \
  EXTERN template class RxDispatcher<float, 5>;

BOOMRT_SHIPPED_RX_DISPATCHERS(extern)

}  // namespace boomrt::can
