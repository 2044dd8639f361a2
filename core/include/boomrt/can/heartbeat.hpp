#pragma once
// Heartbeats, one each way: ECU -> boom (GE 0x01, ECU source address) and boom
// sensors -> ECU (GE 0x02, boom-sensor source address). Same layout: byte 1 bits
// 4-7 node state; bytes 2-5 uptime in ms (uint32, wraps after 49.7 days); byte 6
// protocol version of the message set (kProtocolVersion); byte 7 reserved (0).
// The alive counter is the liveness signal; the E2E receiver's timeout detects a
// silent peer.
#include <cstdint>

#include "boomrt/can/message_codec.hpp"

namespace boomrt::can {

constexpr std::uint8_t kProtocolVersion = 1;

enum class NodeState : std::uint8_t {
  kInit = 0,
  kOperational = 1,
  kDegraded = 2,
  kFault = 3,
};
constexpr std::uint8_t kNodeStateMax = 3;

struct Heartbeat {
  NodeState state = NodeState::kInit;
  std::uint32_t uptime_ms = 0;
  std::uint8_t protocol_version = kProtocolVersion;
};

template <Sender kFrom>
struct HeartbeatMessage {
  using Value = Heartbeat;
  static constexpr MessageSpec kSpec{kFrom == Sender::kEcu ? "EcuHeartbeat" : "BoomHeartbeat",
                                     kFrom == Sender::kEcu ? ge::kEcuHeartbeat : ge::kBoomHeartbeat,
                                     6, kFrom, 1};
  static constexpr SignalSpec kState{12, 4, false, 1.0, 0.0, 0.0, 3.0};
  static constexpr SignalSpec kUptime{16, 32, false, 1.0, 0.0, 0.0, 4294967295.0};
  static constexpr SignalSpec kVersion{48, 8, false, 1.0, 0.0, 0.0, 255.0};

  static EncodeStatus pack(const Value& v, unsigned /*frame*/, Payload& d) {
    EncodeStatus st = EncodeStatus::kOk;
    auto state = static_cast<std::uint8_t>(v.state);
    if (state > kNodeStateMax) {
      state = static_cast<std::uint8_t>(NodeState::kFault);
      st = EncodeStatus::kSaturated;
    }
    put_raw(d, kState, state);
    put_raw(d, kUptime, v.uptime_ms);
    put_raw(d, kVersion, v.protocol_version);
    return st;
  }

  static void unpack(const Payload& d, unsigned /*frame*/, Value& v, bool& out_of_range) {
    const auto state = static_cast<std::uint8_t>(get_raw(d, kState));
    if (state > kNodeStateMax) {
      v.state = NodeState::kFault;
      out_of_range = true;
    } else {
      v.state = static_cast<NodeState>(state);
    }
    v.uptime_ms = static_cast<std::uint32_t>(get_raw(d, kUptime));
    v.protocol_version = static_cast<std::uint8_t>(get_raw(d, kVersion));
  }
};

using EcuHeartbeatMessage = HeartbeatMessage<Sender::kEcu>;
using BoomHeartbeatMessage = HeartbeatMessage<Sender::kBoomSensor>;

}  // namespace boomrt::can
