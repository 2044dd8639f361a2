#pragma once
// CRC-8/SAE-J1850: poly 0x1D, init 0xFF, no reflection, final xor 0xFF; check value
// 0x4B over "123456789". Table-driven, the table built at compile time.
#include <array>
#include <cstddef>
#include <cstdint>

namespace boomrt::can {

constexpr std::uint8_t kCrc8Poly = 0x1D;
constexpr std::uint8_t kCrc8Init = 0xFF;
constexpr std::uint8_t kCrc8XorOut = 0xFF;

constexpr std::array<std::uint8_t, 256> make_crc8_table() {
  std::array<std::uint8_t, 256> t{};
  for (unsigned i = 0; i < 256; ++i) {
    unsigned crc = i;
    for (int b = 0; b < 8; ++b) {
      crc = (crc & 0x80U) != 0 ? ((crc << 1) ^ kCrc8Poly) : (crc << 1);
    }
    t[i] = static_cast<std::uint8_t>(crc & 0xFFU);
  }
  return t;
}

inline constexpr std::array<std::uint8_t, 256> kCrc8Table = make_crc8_table();

// Continues a CRC register (no init, no final xor) over bytes.
constexpr std::uint8_t crc8_update(std::uint8_t reg, const std::uint8_t* bytes, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    reg = kCrc8Table[static_cast<std::uint8_t>(reg ^ bytes[i])];
  }
  return reg;
}

// The complete CRC-8/SAE-J1850 of a buffer.
constexpr std::uint8_t crc8_sae_j1850(const std::uint8_t* bytes, std::size_t n) {
  return static_cast<std::uint8_t>(crc8_update(kCrc8Init, bytes, n) ^ kCrc8XorOut);
}

// The same, out of line (core/src/can/e2e_instantiations.cpp), for callers that
// want one symbol rather than a header template.
std::uint8_t crc8_sae_j1850_bytes(const std::uint8_t* bytes, std::size_t n);

}  // namespace boomrt::can
