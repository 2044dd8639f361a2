#pragma once
// boomrt's whole CAN message set for a boom of N joints, scalar S.
//
//   message           GE (PGN)            prio sender  frames  rate
//   EcuHeartbeat      0x01 (0xFF01)       6    ECU     1       10 Hz
//   BoomHeartbeat     0x02 (0xFF02)       6    boom    1       10 Hz
//   ControllerStatus  0x03 (0xFF03)       6    ECU     1       10 Hz
//   JointPositions    0x10+k (0xFF10+k)   2    boom    (N+1)/2 1 kHz
//   JointCommands     0x20+k (0xFF20+k)   2    ECU     (N+1)/2 1 kHz
//   WheelLoads        0x30 (0xFF30)       4    ECU     1       100 Hz
//   CgWrench          0x31, 0x32          4    ECU     2       100 Hz
//   Stability         0x33 (0xFF33)       3    ECU     1       100 Hz
//   EnvelopeStatus    0x34 (0xFF34)       3    ECU     1       100 Hz
//   PayloadEstimate   0x35 (0xFF35)       4    ECU     1       10 Hz
//   SetPoint          0x40+k (0xFF40+k)   3    operator 1+(N+1)/2 10 Hz
//   JointEfforts      0x50+k (0xFF50+k)   3    boom    (N+1)/2 100 Hz
//   TipSetPoint       0x60..0x62          3    operator 3      10 Hz
//   TipStatus         0x63..0x64          4    ECU     2       10 Hz
// docs/can.md and config/boomrt.dbc describe every bit.
#include "boomrt/can/cg_wrench.hpp"
#include "boomrt/can/controller_status.hpp"
#include "boomrt/can/envelope_status.hpp"
#include "boomrt/can/heartbeat.hpp"
#include "boomrt/can/joint_efforts.hpp"
#include "boomrt/can/joint_commands.hpp"
#include "boomrt/can/joint_positions.hpp"
#include "boomrt/can/payload_estimate.hpp"
#include "boomrt/can/set_point.hpp"
#include "boomrt/can/stability.hpp"
#include "boomrt/can/tip_set_point.hpp"
#include "boomrt/can/tip_status.hpp"
#include "boomrt/can/wheel_loads.hpp"

namespace boomrt::can {

enum class MessageKind : std::uint8_t {
  kNone = 0,  // not a boomrt message
  kEcuHeartbeat,
  kBoomHeartbeat,
  kControllerStatus,
  kJointPositions,
  kJointCommands,
  kWheelLoads,
  kCgWrench,
  kStability,
  kEnvelopeStatus,
  kSetPoint,
  kJointEfforts,
  kPayloadEstimate,
  kTipSetPoint,
  kTipStatus,
};

constexpr const char* to_string(MessageKind k) {
  switch (k) {
    case MessageKind::kNone: return "none";
    case MessageKind::kEcuHeartbeat: return "EcuHeartbeat";
    case MessageKind::kBoomHeartbeat: return "BoomHeartbeat";
    case MessageKind::kControllerStatus: return "ControllerStatus";
    case MessageKind::kJointPositions: return "JointPositions";
    case MessageKind::kJointCommands: return "JointCommands";
    case MessageKind::kWheelLoads: return "WheelLoads";
    case MessageKind::kCgWrench: return "CgWrench";
    case MessageKind::kStability: return "Stability";
    case MessageKind::kEnvelopeStatus: return "EnvelopeStatus";
    case MessageKind::kSetPoint: return "SetPoint";
    case MessageKind::kJointEfforts: return "JointEfforts";
    case MessageKind::kPayloadEstimate: return "PayloadEstimate";
    case MessageKind::kTipSetPoint: return "TipSetPoint";
    case MessageKind::kTipStatus: return "TipStatus";
  }
  return "?";
}

template <typename S, int N>
struct MessageSet {
  using EcuHeartbeat = EcuHeartbeatMessage;
  using BoomHeartbeat = BoomHeartbeatMessage;
  using Status = ControllerStatusMessage;
  using Positions = JointPositionsMessage<S, N>;
  using Commands = JointCommandsMessage<S, N>;
  using Wheels = WheelLoadsMessage<S>;
  using Wrench = CgWrenchMessage<S>;
  using Stability = StabilityMessage<S>;
  using Envelope = EnvelopeStatusMessage<S>;
  using SetPoint = SetPointMessage<S, N>;
  using Efforts = JointEffortsMessage<S, N>;
  using Payload = PayloadEstimateMessage<S>;
  using TipSetPoint = TipSetPointMessage<S>;
  using TipStatus = TipStatusMessage<S>;
};

// The message a group extension belongs to (kNone for an unused one); which
// frame of it is (ge - first ge of the message).
template <int N>
constexpr MessageKind message_kind(std::uint8_t group_extension) {
  constexpr unsigned frames = (N + 1) / 2;
  const unsigned g = group_extension;
  if (g == ge::kEcuHeartbeat) return MessageKind::kEcuHeartbeat;
  if (g == ge::kBoomHeartbeat) return MessageKind::kBoomHeartbeat;
  if (g == ge::kControllerStatus) return MessageKind::kControllerStatus;
  if (g >= ge::kJointPositions && g < ge::kJointPositions + frames) return MessageKind::kJointPositions;
  if (g >= ge::kJointCommands && g < ge::kJointCommands + frames) return MessageKind::kJointCommands;
  if (g == ge::kWheelLoads) return MessageKind::kWheelLoads;
  if (g == ge::kCgForce || g == ge::kCgMoment) return MessageKind::kCgWrench;
  if (g == ge::kStability) return MessageKind::kStability;
  if (g == ge::kEnvelopeStatus) return MessageKind::kEnvelopeStatus;
  if (g == ge::kPayloadEstimate) return MessageKind::kPayloadEstimate;
  if (g >= ge::kSetPoint && g < ge::kSetPoint + 1 + frames) return MessageKind::kSetPoint;
  if (g >= ge::kJointEfforts && g < ge::kJointEfforts + frames) return MessageKind::kJointEfforts;
  if (g >= ge::kTipSetPoint && g < ge::kTipSetPoint + TipSetPointMessage<double>::kSpec.frames) {
    return MessageKind::kTipSetPoint;
  }
  if (g >= ge::kTipStatus && g < ge::kTipStatus + TipStatusMessage<double>::kSpec.frames) return MessageKind::kTipStatus;
  return MessageKind::kNone;
}

}  // namespace boomrt::can

// Last: the shipped instantiations, declared extern, need the whole set above.
#include "boomrt/can/shipped_messages.hpp"
