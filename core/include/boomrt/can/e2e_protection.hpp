#pragma once
// boomrt's E2E protection, in the manner of AUTOSAR E2E Profile 1 (one pass, not
// Profile 1's chained CRC calls, so the parameters are exactly CRC-8/SAE-J1850):
//   byte 0          CRC-8/SAE-J1850 over: data ID low byte, data ID high byte,
//                   then payload bytes 1..7 (every byte but the CRC byte)
//   byte 1 bits 0-3 alive counter 0..14, +1 per sample, 14 wraps to 0; 15 is invalid
// Every protected frame is a 29-bit data frame of 8 bytes.
#include <cstdint>

#include "boomrt/can/crc8_sae_j1850.hpp"
#include "boomrt/can/frame.hpp"
#include "boomrt/can/status.hpp"

namespace boomrt::can {

constexpr std::uint8_t kE2eDlc = 8;
constexpr std::uint8_t kE2eMaxCounter = 14;
constexpr std::uint8_t kE2eCounterModulus = kE2eMaxCounter + 1;  // 15 values 0..14
constexpr unsigned kE2eCrcByte = 0;
constexpr unsigned kE2eCounterByte = 1;

constexpr std::uint8_t next_alive_counter(std::uint8_t c) {
  return c >= kE2eMaxCounter ? std::uint8_t{0} : static_cast<std::uint8_t>(c + 1U);
}

constexpr std::uint8_t alive_counter(const Frame& f) {
  return static_cast<std::uint8_t>(f.data[kE2eCounterByte] & 0x0FU);
}

// The E2E CRC of a frame's data for a data ID (byte 0 is not read).
constexpr std::uint8_t e2e_crc(std::uint16_t data_id, const std::array<std::uint8_t, 8>& data) {
  const std::uint8_t id_bytes[2] = {static_cast<std::uint8_t>(data_id & 0xFFU),
                                    static_cast<std::uint8_t>(data_id >> 8)};
  std::uint8_t reg = crc8_update(kCrc8Init, id_bytes, 2);
  reg = crc8_update(reg, data.data() + 1, 7);
  return static_cast<std::uint8_t>(reg ^ kCrc8XorOut);
}

// Writes the counter nibble (keeping bits 4-7 of byte 1), then the CRC byte.
// The caller has checked counter <= 14.
constexpr void e2e_protect(Frame& f, std::uint16_t data_id, std::uint8_t counter) {
  f.data[kE2eCounterByte] =
      static_cast<std::uint8_t>((f.data[kE2eCounterByte] & 0xF0U) | (counter & 0x0FU));
  f.data[kE2eCrcByte] = e2e_crc(data_id, f.data);
}

// The frame checks common to every boomrt message: a 29-bit data frame with the
// expected identifier, DLC 8, a matching CRC and a valid counter, in that order.
inline DecodeStatus e2e_check(const Frame& f, std::uint32_t expected_id29,
                                 std::uint16_t data_id) {
  if (!f.extended() || f.remote() || f.error() || f.id != expected_id29) {
    return DecodeStatus::kWrongId;
  }
  if (f.dlc != kE2eDlc) return DecodeStatus::kBadDlc;
  if (f.data[kE2eCrcByte] != e2e_crc(data_id, f.data)) return DecodeStatus::kBadCrc;
  if (alive_counter(f) > kE2eMaxCounter) return DecodeStatus::kBadCounter;
  return DecodeStatus::kOk;
}

}  // namespace boomrt::can
