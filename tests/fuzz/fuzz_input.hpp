#pragma once
// How the CAN fuzz target reads its input: a sequence of 16-byte records, each one
// received frame. Shared with the seed-corpus generator so seeds are valid inputs.
//   byte 0      bit 0 extended, bit 1 remote, bit 2 error frame,
//               bit 7: re-protect (write the E2E CRC that the id's PGN would carry,
//               so the fuzzer reaches the decoders' field checks, not only the CRC)
//   bytes 1-4   identifier, little-endian
//   byte 5      DLC (any value 0..255: the codec must refuse the bad ones)
//   bytes 6-13  data
//   bytes 14-15 time step to this frame [us], little-endian
#include <cstddef>
#include <cstdint>

#include "boomrt/can/e2e_protection.hpp"
#include "boomrt/can/frame.hpp"
#include "boomrt/can/j1939_id.hpp"

namespace boomrt::fuzz {

constexpr std::size_t kRecordSize = 16;
constexpr std::uint8_t kReprotect = 0x80;

struct Record {
  can::Frame frame;
  std::uint16_t dt_us = 0;
};

inline Record read_record(const std::uint8_t* r) {
  Record out;
  out.frame.flags = static_cast<std::uint8_t>(r[0] & 0x07U);
  out.frame.id = static_cast<std::uint32_t>(r[1]) | (static_cast<std::uint32_t>(r[2]) << 8) |
                 (static_cast<std::uint32_t>(r[3]) << 16) | (static_cast<std::uint32_t>(r[4]) << 24);
  out.frame.dlc = r[5];
  for (std::size_t i = 0; i < 8; ++i) out.frame.data[i] = r[6 + i];
  out.dt_us = static_cast<std::uint16_t>(r[14] | (r[15] << 8));
  if ((r[0] & kReprotect) != 0) {
    const auto ps = static_cast<std::uint16_t>((out.frame.id >> 8) & 0xFFU);
    out.frame.data[0] = can::e2e_crc(static_cast<std::uint16_t>(0xFF00U | ps), out.frame.data);
  }
  return out;
}

inline void write_record(const can::Frame& f, std::uint16_t dt_us, bool reprotect, std::uint8_t* r) {
  r[0] = static_cast<std::uint8_t>((f.flags & 0x07U) | (reprotect ? kReprotect : 0U));
  for (std::size_t i = 0; i < 4; ++i) r[1 + i] = static_cast<std::uint8_t>(f.id >> (8 * i));
  r[5] = f.dlc;
  for (std::size_t i = 0; i < 8; ++i) r[6 + i] = f.data[i];
  r[14] = static_cast<std::uint8_t>(dt_us & 0xFFU);
  r[15] = static_cast<std::uint8_t>(dt_us >> 8);
}

}  // namespace boomrt::fuzz
