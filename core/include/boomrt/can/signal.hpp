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

// Intel (little-endian) bit fields, a byte at a time over the bytes the field
// touches only. Caller guarantees 1 <= length <= 64 and start + length <= 64.
constexpr void put_bits(Payload& d, unsigned start, unsigned length, std::uint64_t raw) {
  const unsigned end = start + length;
  for (unsigned bit = start; bit < end;) {
    const unsigned off = bit % 8U;
    const unsigned n = (8U - off) < (end - bit) ? (8U - off) : (end - bit);
    const auto mask = static_cast<std::uint8_t>(((1U << n) - 1U) << off);
    const auto val = static_cast<std::uint8_t>(((raw >> (bit - start)) << off) & mask);
    d[bit / 8U] = static_cast<std::uint8_t>((d[bit / 8U] & static_cast<std::uint8_t>(~mask)) | val);
    bit += n;
  }
}

constexpr std::uint64_t get_bits(const Payload& d, unsigned start, unsigned length) {
  const unsigned end = start + length;
  std::uint64_t raw = 0;
  for (unsigned bit = start; bit < end;) {
    const unsigned off = bit % 8U;
    const unsigned n = (8U - off) < (end - bit) ? (8U - off) : (end - bit);
    const std::uint64_t field = (static_cast<unsigned>(d[bit / 8U]) >> off) & ((1U << n) - 1U);
    raw |= field << (bit - start);
    bit += n;
  }
  return raw;
}

// Raw value of a signal, sign-extended when the signal is signed.
constexpr std::int64_t get_raw(const Payload& d, const SignalSpec& s) {
  const std::uint64_t u = get_bits(d, s.start_bit, s.length);
  // Arithmetic, not a branch on the sign: the same instructions for every value.
  const std::uint64_t negative = static_cast<std::uint64_t>(s.is_signed) & ((u >> (s.length - 1U)) & 1U);
  return static_cast<std::int64_t>(u - ((negative << (s.length - 1U)) << 1U));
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
  // Rounding in double keeps 24-bit raw values exact for float inputs too; half
  // away from zero, like llround, without the library call. min and max lie on the
  // raw grid, so the clamp below only guards the bit width.
  const double scaled = (static_cast<double>(value) - s.offset) / s.factor;
  std::int64_t raw = scaled >= 0.0 ? static_cast<std::int64_t>(scaled + 0.5)
                                   : -static_cast<std::int64_t>(-scaled + 0.5);
  const std::int64_t bits_lo = s.is_signed ? -(std::int64_t{1} << (s.length - 1U)) : 0;
  const std::int64_t bits_hi = s.is_signed ? (std::int64_t{1} << (s.length - 1U)) - 1
                                           : (std::int64_t{1} << s.length) - 1;
  if (raw < bits_lo) raw = bits_lo;
  if (raw > bits_hi) raw = bits_hi;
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

// An enum carried in an unsigned field whose defined values are 0 .. spec.max.
// put_enum writes a defined value and returns false (payload untouched) for any
// other; get_enum returns the value read, or `substitute` with out_of_range set.
template <typename E>
constexpr bool put_enum(Payload& d, const SignalSpec& s, E value) {
  const auto raw = static_cast<std::uint64_t>(value);
  if (static_cast<double>(raw) > s.max) return false;
  put_bits(d, s.start_bit, s.length, raw);
  return true;
}

template <typename E>
constexpr E get_enum(const Payload& d, const SignalSpec& s, E substitute, bool& out_of_range) {
  const std::uint64_t raw = get_bits(d, s.start_bit, s.length);
  if (static_cast<double>(raw) > s.max) {
    out_of_range = true;
    return substitute;
  }
  return static_cast<E>(raw);
}

// Worst of two encode results: refusals beat saturation beats ok.
constexpr EncodeStatus worst(EncodeStatus a, EncodeStatus b) {
  return static_cast<std::uint8_t>(a) >= static_cast<std::uint8_t>(b) ? a : b;
}

}  // namespace boomrt::can
