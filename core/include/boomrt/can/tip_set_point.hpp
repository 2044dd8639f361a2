#pragma once
// Tip set point, operator -> ECU: where the bucket tip should go, in what time and
// how the boom should be shaped on the way. 3 frames, one alive counter per sample:
//   frame 0 (GE 0x60)  byte 1 bits 4-6 mode (TipMode); bytes 2-3 move time, 16-bit
//                      unsigned, 1 ms per bit, 0..65.535 s; byte 4 sequence (uint8,
//                      the operator bumps it for every new request)
//   frame 1 (GE 0x61)  tip x (bytes 2-4) and y (bytes 5-7)
//   frame 2 (GE 0x62)  tip z (bytes 2-4)
// Tip coordinates: truck axes (ISO 8855: x forward, y left, z up, origin at the
// sprung CG), 24-bit signed, 1e-5 m per bit, -83.88608..83.88607 m.
// The operator sends it periodically (10 Hz, like SetPoint); a sample whose sequence
// differs from the previous one starts a request, a repeat changes nothing.
// An undefined mode is refused on encode (kRefusedValue: no mode is a safe stand-in
// for another) and on decode reported (kOutOfRange); the receive slot never delivers
// such a sample (kOutOfRangeUsable).
#include <array>
#include <cstdint>

#include "boomrt/can/joint_pairs.hpp"
#include "boomrt/can/message_codec.hpp"

namespace boomrt::can {

// What the operator asks for (wire values).
enum class TipMode : std::uint8_t {
  kStable = 0,     // move the tip to tip_truck_m with the stability-optimal boom shape
  kNearest = 1,    // the same, with the shape nearest the present joints (no morphing)
  kRebalance = 2,  // hold the tip where it is and move the boom's free joint to the best margin (tip ignored)
};
constexpr std::uint8_t kTipModeMax = 2;

constexpr const char* to_string(TipMode m) {
  switch (m) {
    case TipMode::kStable: return "stable";
    case TipMode::kNearest: return "nearest";
    case TipMode::kRebalance: return "rebalance";
  }
  return "?";
}

// false (out untouched) for a value TipMode does not define.
constexpr bool tip_mode_from(std::uint8_t raw, TipMode& out) {
  if (raw > kTipModeMax) return false;
  out = static_cast<TipMode>(raw);
  return true;
}

template <typename S>
struct TipSetPoint {
  std::array<S, 3> tip_truck_m{};  // x, y, z in truck axes (ISO 8855, origin at the sprung CG) [m]
  S move_time_s = 0;               // time for the whole move (0: as fast as the limits allow)
  std::uint8_t sequence = 0;       // a new value starts a request
  TipMode mode = TipMode::kStable;
};

constexpr std::uint8_t kTipSetPointFrames = 3;

template <typename S>
struct TipSetPointMessage {
  using Value = TipSetPoint<S>;
  static constexpr MessageSpec kSpec{"TipSetPoint", ge::kTipSetPoint, 3, Sender::kOperator,
                                     kTipSetPointFrames};
  // A sample with a field out of range (an undefined mode) is not acted on.
  static constexpr bool kOutOfRangeUsable = false;
  static constexpr SignalSpec kMode{12, 3, false, 1.0, 0.0, 0.0, double{kTipModeMax}};
  static constexpr SignalSpec kMoveTime{16, 16, false, 1e-3, 0.0, 0.0, 65.535};
  static constexpr SignalSpec kSequence{32, 8, false, 1.0, 0.0, 0.0, 255.0};
  static constexpr SignalSpec kTip[2] = {
      {16, 24, true, 1e-5, 0.0, -83.88608, 83.88607},
      {40, 24, true, 1e-5, 0.0, -83.88608, 83.88607},
  };

  static EncodeStatus pack(const Value& v, unsigned k, Payload& d) {
    if (k == 0) {
      if (!put_enum(d, kMode, v.mode)) return EncodeStatus::kRefusedValue;
      put_raw(d, kSequence, v.sequence);
      return put_physical(d, kMoveTime, v.move_time_s);
    }
    return put_joint_pair(d, k - 1, kTip, v.tip_truck_m);  // x, y; then z
  }

  static void unpack(const Payload& d, unsigned k, Value& v, bool& out_of_range) {
    if (k == 0) {
      // The substitute is only what a direct decode returns; the slot drops the sample.
      v.mode = get_enum(d, kMode, TipMode::kNearest, out_of_range);
      v.sequence = static_cast<std::uint8_t>(get_raw(d, kSequence));
      v.move_time_s = get_physical<S>(d, kMoveTime, out_of_range);
      return;
    }
    get_joint_pair(d, k - 1, kTip, v.tip_truck_m, out_of_range);
  }
};

}  // namespace boomrt::can
