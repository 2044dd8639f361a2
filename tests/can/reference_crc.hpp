#pragma once
// Bit-at-a-time CRC-8/SAE-J1850 straight from its definition (poly 0x1D, init 0xFF,
// no reflection, xorout 0xFF): the tests' independent reference for the codec's
// table-driven CRC and its E2E variant.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace boomrt::test {

inline std::uint8_t reference_crc8_j1850(const std::vector<std::uint8_t>& bytes) {
  unsigned crc = 0xFF;
  for (std::uint8_t b : bytes) {
    crc ^= b;
    for (int i = 0; i < 8; ++i) {
      crc = (crc & 0x80U) != 0 ? ((crc << 1) ^ 0x1DU) & 0xFFU : (crc << 1) & 0xFFU;
    }
  }
  return static_cast<std::uint8_t>(crc ^ 0xFFU);
}

// boomrt's E2E CRC as docs/can.md states it: data ID low byte, high byte, then
// payload bytes 1..7.
inline std::uint8_t reference_e2e_crc(std::uint16_t data_id, const std::uint8_t* data8) {
  std::vector<std::uint8_t> buf{static_cast<std::uint8_t>(data_id & 0xFF),
                                static_cast<std::uint8_t>(data_id >> 8)};
  for (int i = 1; i < 8; ++i) buf.push_back(data8[i]);
  return reference_crc8_j1850(buf);
}

}  // namespace boomrt::test
