// The non-template E2E pieces, compiled once into the core archive: the CRC table
// and compile-time proofs of the CRC's check value and the counter wrap.
#include "boomrt/can/crc8_sae_j1850.hpp"
#include "boomrt/can/e2e_protection.hpp"

namespace boomrt::can {

namespace {
constexpr std::uint8_t kCheckInput[9] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
static_assert(crc8_sae_j1850(kCheckInput, 9) == 0x4B, "CRC-8/SAE-J1850 check value");
static_assert(next_alive_counter(14) == 0 && next_alive_counter(0) == 1, "counter wrap");
}  // namespace

// Out-of-line entry point for C callers and for code that prefers no templates.
std::uint8_t crc8_sae_j1850_bytes(const std::uint8_t* bytes, std::size_t n) {
  return crc8_sae_j1850(bytes, n);
}

}  // namespace boomrt::can
