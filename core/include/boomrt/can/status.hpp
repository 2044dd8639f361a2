#pragma once
// Status codes and error counters of the CAN codec. Every error path of an encode
// or decode bumps one monotonic counter here (libcanard style), so telemetry can
// report what the codec refused without any logging on the real-time path.
#include <cstdint>

namespace boomrt::can {

enum class EncodeStatus : std::uint8_t {
  kOk = 0,
  kSaturated,       // a value lay outside its signal's range: clamped, frame written
  kRefusedNaN,      // a value was NaN: nothing written
  kBadCounter,      // alive counter > 14: nothing written
  kBadFrameIndex,   // frame index beyond the message's frame count: nothing written
  kRefusedValue,    // an enum value the message does not define, where no value is a
                    // safe stand-in (an operator's request): nothing written
};

enum class DecodeStatus : std::uint8_t {
  kOk = 0,
  kWrongId,         // not this message's identifier (or not a 29-bit data frame)
  kBadDlc,          // length other than 8
  kBadCrc,          // E2E CRC mismatch
  kBadCounter,      // alive counter 15 (invalid)
  kOutOfRange,      // CRC fine but a field beyond its documented range: clamped, reported
};

// Monotonic; never reset on the real-time path. Unsigned wrap after 2^32 events is
// the only way a count decreases.
struct CodecCounters {
  std::uint32_t encoded = 0;
  std::uint32_t encode_saturated = 0;
  std::uint32_t encode_refused_nan = 0;
  std::uint32_t encode_bad_counter = 0;
  std::uint32_t encode_bad_frame_index = 0;
  std::uint32_t encode_refused_value = 0;
  std::uint32_t decoded = 0;
  std::uint32_t decode_wrong_id = 0;
  std::uint32_t decode_bad_dlc = 0;
  std::uint32_t decode_bad_crc = 0;
  std::uint32_t decode_bad_counter = 0;
  std::uint32_t decode_out_of_range = 0;
};

// Bumps the counter that belongs to a status (kOk counts as encoded/decoded).
constexpr void count(CodecCounters& c, EncodeStatus s) {
  switch (s) {
    case EncodeStatus::kOk: ++c.encoded; break;
    case EncodeStatus::kSaturated: ++c.encoded; ++c.encode_saturated; break;
    case EncodeStatus::kRefusedNaN: ++c.encode_refused_nan; break;
    case EncodeStatus::kBadCounter: ++c.encode_bad_counter; break;
    case EncodeStatus::kBadFrameIndex: ++c.encode_bad_frame_index; break;
    case EncodeStatus::kRefusedValue: ++c.encode_refused_value; break;
  }
}

constexpr void count(CodecCounters& c, DecodeStatus s) {
  switch (s) {
    case DecodeStatus::kOk: ++c.decoded; break;
    case DecodeStatus::kWrongId: ++c.decode_wrong_id; break;
    case DecodeStatus::kBadDlc: ++c.decode_bad_dlc; break;
    case DecodeStatus::kBadCrc: ++c.decode_bad_crc; break;
    case DecodeStatus::kBadCounter: ++c.decode_bad_counter; break;
    case DecodeStatus::kOutOfRange: ++c.decoded; ++c.decode_out_of_range; break;
  }
}

constexpr const char* to_string(EncodeStatus s) {
  switch (s) {
    case EncodeStatus::kOk: return "ok";
    case EncodeStatus::kSaturated: return "saturated";
    case EncodeStatus::kRefusedNaN: return "refused-nan";
    case EncodeStatus::kBadCounter: return "bad-counter";
    case EncodeStatus::kBadFrameIndex: return "bad-frame-index";
    case EncodeStatus::kRefusedValue: return "refused-value";
  }
  return "?";
}

constexpr const char* to_string(DecodeStatus s) {
  switch (s) {
    case DecodeStatus::kOk: return "ok";
    case DecodeStatus::kWrongId: return "wrong-id";
    case DecodeStatus::kBadDlc: return "bad-dlc";
    case DecodeStatus::kBadCrc: return "bad-crc";
    case DecodeStatus::kBadCounter: return "bad-counter";
    case DecodeStatus::kOutOfRange: return "out-of-range";
  }
  return "?";
}

// The data of a frame is usable: decoded, possibly with a clamped field.
constexpr bool usable(DecodeStatus s) {
  return s == DecodeStatus::kOk || s == DecodeStatus::kOutOfRange;
}

}  // namespace boomrt::can
