#pragma once
// What identifies a boomrt message on the bus: its group extension (the PS byte of
// a proprietary-B PGN), J1939 priority, sending node and number of frames. A
// message of k frames uses k consecutive group extensions. Each frame's E2E data
// ID is its PGN's low 16 bits: 0xFF00 + group extension.
#include <cstdint>

#include "boomrt/can/j1939_id.hpp"

namespace boomrt::can {

struct MessageSpec {
  const char* name;               // DBC message name (of frame 0; others get a suffix)
  std::uint8_t group_extension;   // of frame 0
  std::uint8_t priority;          // 0..7
  Sender sender;
  std::uint8_t frames;            // 1.. consecutive group extensions
};

// Group extensions of boomrt's message set (PGN = 0xFF00 + GE).
namespace ge {
constexpr std::uint8_t kEcuHeartbeat = 0x01;
constexpr std::uint8_t kBoomHeartbeat = 0x02;
constexpr std::uint8_t kControllerStatus = 0x03;
constexpr std::uint8_t kJointPositions = 0x10;  // 0x10..0x1F, one per frame
constexpr std::uint8_t kJointCommands = 0x20;   // 0x20..0x2F, one per frame
constexpr std::uint8_t kWheelLoads = 0x30;
constexpr std::uint8_t kCgForce = 0x31;
constexpr std::uint8_t kCgMoment = 0x32;
constexpr std::uint8_t kStability = 0x33;
constexpr std::uint8_t kEnvelopeStatus = 0x34;
constexpr std::uint8_t kPayloadEstimate = 0x35;
constexpr std::uint8_t kSetPoint = 0x40;        // 0x40..0x4F, one per frame
constexpr std::uint8_t kJointEfforts = 0x50;    // 0x50..0x5F, one per frame
constexpr std::uint8_t kTipSetPoint = 0x60;     // 0x60..0x62, one per frame
constexpr std::uint8_t kTipStatus = 0x63;       // 0x63..0x64, one per frame
// Free: 0x04..0x0F, 0x36..0x3F, 0x65..0xFF.
}  // namespace ge

// Frames carried per multi-frame block at most (one group-extension block of 16).
constexpr unsigned kMaxFramesPerMessage = 16;

constexpr std::uint16_t data_id(const MessageSpec& m, unsigned frame_index) {
  return static_cast<std::uint16_t>(0xFF00U | ((m.group_extension + frame_index) & 0xFFU));
}

constexpr std::uint32_t frame_id(const MessageSpec& m, const CanAddressing& a,
                                 unsigned frame_index) {
  return make_id(m.priority, static_cast<std::uint8_t>((m.group_extension + frame_index) & 0xFFU),
                 source_address(a, m.sender));
}

// The frame index of a 29-bit id within a message, or -1 when the id is not one of
// its frames (priority, PGN and source address must all match).
constexpr int match_frame(const MessageSpec& m, const CanAddressing& a, std::uint32_t id29) {
  const J1939Id id = parse_id(id29);
  if (!is_proprietary_b(id) || id.source_address != source_address(a, m.sender) ||
      id.priority != m.priority || (id29 & ~kIdMask29) != 0) {
    return -1;
  }
  const unsigned ps = id.pdu_specific();
  if (ps < m.group_extension || ps >= static_cast<unsigned>(m.group_extension) + m.frames) {
    return -1;
  }
  return static_cast<int>(ps - m.group_extension);
}

}  // namespace boomrt::can
