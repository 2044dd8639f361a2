#pragma once
// A signal inside an 8-byte payload, as the DBC file describes it: Intel byte
// order (little-endian, start bit = the least significant bit, DBC "@1"), length,
// sign, physical = raw * factor + offset, physical range [min, max].
// Encoding clamps to the range and says so; NaN is refused, never encoded.
#include <array>
#include <cmath>
#include <cstdint>

#include "boomrt/can/status.hpp"

namespace boomrt::can {

struct SignalSpec {
  std::uint8_t start_bit;  // 0..63, least significant bit of the raw value
  std::uint8_t length;     // 1..32 bits
  bool is_signed;          // two's complement raw value
  double factor;
  double offset;
  double min;              // physical range; lies inside what the raw bits hold
  double max;
};

using Payload = std::array<std::uint8_t, 8>;

// The payload as one little-endian 64-bit word: Intel signals are then plain
// shifts and masks.
constexpr std::uint64_t load_le(const Payload& d) {
  std::uint64_t w = 0;
  for (unsigned i = 8; i-- > 0;) w = (w << 8) | d[i];
  return w;
}

constexpr void store_le(Payload& d, std::uint64_t w) {
  for (unsigned i = 0; i < 8; ++i) d[i] = static_cast<std::uint8_t>((w >> (8U * i)) & 0xFFU);
}

constexpr std::uint64_t low_mask(unsigned length) {
  return length >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << length) - 1U;
}

// Caller guarantees start + length <= 64.
constexpr void put_bits(Payload& d, unsigned start, unsigned length, std::uint64_t raw) {
  const std::uint64_t mask = low_mask(length) << start;
  store_le(d, (load_le(d) & ~mask) | ((raw << start) & mask));
}

constexpr std::uint64_t get_bits(const Payload& d, unsigned start, unsigned length) {
  return (load_le(d) >> start) & low_mask(length);
}

// Raw value of a signal, sign-extended when the signal is signed.
constexpr std::int64_t get_raw(const Payload& d, const SignalSpec& s) {
  const std::uint64_t u = get_bits(d, s.start_bit, s.length);
  if (s.is_signed && ((u >> (s.length - 1U)) & 1U) != 0) {
    return static_cast<std::int64_t>(u) - (std::int64_t{1} << s.length);
  }
  return static_cast<std::int64_t>(u);
}

constexpr void put_raw(Payload& d, const SignalSpec& s, std::int64_t raw) {
  put_bits(d, s.start_bit, s.length, static_cast<std::uint64_t>(raw));
}

// Encodes a physical value. Returns kSaturated when it was clamped to [min, max]
// (infinities included), kRefusedNaN (payload untouched) for NaN.
template <typename S>
EncodeStatus put_physical(Payload& d, const SignalSpec& s, S value) {
  if (std::isnan(value)) return EncodeStatus::kRefusedNaN;
  EncodeStatus st = EncodeStatus::kOk;
  const S lo = static_cast<S>(s.min);
  const S hi = static_cast<S>(s.max);
  if (value < lo) {
    value = lo;
    st = EncodeStatus::kSaturated;
  } else if (value > hi) {
    value = hi;
    st = EncodeStatus::kSaturated;
  }
  // Rounding in double keeps 24-bit raw values exact for float inputs too.
  const double scaled = (static_cast<double>(value) - s.offset) / s.factor;
  std::int64_t raw = std::llround(scaled);
  const std::int64_t raw_lo = std::llround((s.min - s.offset) / s.factor);
  const std::int64_t raw_hi = std::llround((s.max - s.offset) / s.factor);
  if (raw < raw_lo) raw = raw_lo;
  if (raw > raw_hi) raw = raw_hi;
  put_raw(d, s, raw);
  return st;
}

// Decodes a physical value; a raw value beyond [min, max] is clamped and sets
// out_of_range (the sender never writes one: it means a foreign or broken sender).
template <typename S>
S get_physical(const Payload& d, const SignalSpec& s, bool& out_of_range) {
  double v = static_cast<double>(get_raw(d, s)) * s.factor + s.offset;
  // Within half a step of a limit is the limit itself (raw * factor may land a
  // rounding error beyond it); further out is a sender outside the range.
  const double slack = 0.5 * s.factor;
  if (v < s.min) {
    out_of_range = out_of_range || v < s.min - slack;
    v = s.min;
  } else if (v > s.max) {
    out_of_range = out_of_range || v > s.max + slack;
    v = s.max;
  }
  return static_cast<S>(v);
}

// Worst of two encode results: refusals beat saturation beats ok.
constexpr EncodeStatus worst(EncodeStatus a, EncodeStatus b) {
  return static_cast<std::uint8_t>(a) >= static_cast<std::uint8_t>(b) ? a : b;
}

}  // namespace boomrt::can
