#pragma once
// 29-bit identifiers laid out as SAE J1939: priority (3 bits), extended data page,
// data page, PDU format (PF), PDU specific (PS), source address (SA). boomrt's
// messages are proprietary-B PGNs: PF = 0xFF, PS = the message's group extension,
// so PGN = 0xFF00 + group extension (EDP = DP = 0).
#include <cstdint>

namespace boomrt::can {

// Source addresses of the nodes. Defaults sit in J1939's self-configurable
// range (128..247); a truck integrator sets them to the values of their network.
struct CanAddressing {
  std::uint8_t ecu_source_address = 0x80;
  std::uint8_t boom_sensor_source_address = 0x81;
  std::uint8_t operator_source_address = 0x82;  // operator console (set points)
};

// Which node sends a message.
enum class Sender : std::uint8_t { kEcu = 0, kBoomSensor = 1, kOperator = 2 };

constexpr std::uint8_t source_address(const CanAddressing& a, Sender s) {
  return s == Sender::kEcu          ? a.ecu_source_address
         : s == Sender::kBoomSensor ? a.boom_sensor_source_address
                                    : a.operator_source_address;
}

constexpr std::uint8_t kProprietaryBPduFormat = 0xFF;
constexpr std::uint32_t kIdMask29 = 0x1FFFFFFFU;

struct J1939Id {
  std::uint8_t priority = 6;     // 0 (highest) .. 7
  std::uint32_t pgn = 0;         // 18 bits: EDP, DP, PF, PS
  std::uint8_t source_address = 0;

  constexpr std::uint8_t pdu_format() const { return static_cast<std::uint8_t>((pgn >> 8) & 0xFFU); }
  constexpr std::uint8_t pdu_specific() const { return static_cast<std::uint8_t>(pgn & 0xFFU); }
};

constexpr std::uint32_t proprietary_b_pgn(std::uint8_t group_extension) {
  return (static_cast<std::uint32_t>(kProprietaryBPduFormat) << 8) | group_extension;
}

// Builds the 29-bit identifier; out-of-range priority/PGN bits are masked off.
constexpr std::uint32_t make_id(const J1939Id& id) {
  return (static_cast<std::uint32_t>(id.priority & 0x7U) << 26) | ((id.pgn & 0x3FFFFU) << 8) |
         id.source_address;
}

constexpr std::uint32_t make_id(std::uint8_t priority, std::uint8_t group_extension,
                                std::uint8_t source_address) {
  return make_id(J1939Id{priority, proprietary_b_pgn(group_extension), source_address});
}

constexpr J1939Id parse_id(std::uint32_t id29) {
  J1939Id out;
  out.priority = static_cast<std::uint8_t>((id29 >> 26) & 0x7U);
  out.pgn = (id29 >> 8) & 0x3FFFFU;
  out.source_address = static_cast<std::uint8_t>(id29 & 0xFFU);
  return out;
}

// A proprietary-B PGN (PF = 0xFF, EDP = DP = 0): the format boomrt uses.
constexpr bool is_proprietary_b(const J1939Id& id) {
  return (id.pgn >> 8) == kProprietaryBPduFormat;
}

}  // namespace boomrt::can
