#pragma once
// Stability measures, ECU -> bus.
//   min load ratio       the smallest wheel load over its static value: 16-bit
//                        unsigned, 1e-4 per bit, 0..6.5535 (0 = a wheel lifted)
//   CoP margin [m]       centre of pressure's distance to the nearest edge of the
//                        wheel polygon, negative outside: 16-bit signed, 1e-4 m,
//                        -3.2768..3.2767 m
//   force angle [rad]    Papadopoulos-Rey force-angle measure: the smallest angle
//                        between the net force and a tip-over axis normal, negative
//                        once tipping: 16-bit signed, 1e-4 rad, -3.2768..3.2767
//   critical edge        byte 1 bits 4-6: the wheel-polygon edge nearest to tipping
//   tip-over             byte 1 bit 7: a tip-over threshold is crossed
#include <cstdint>

#include "boomrt/can/message_codec.hpp"

namespace boomrt::can {

enum class TipEdge : std::uint8_t {
  kFront = 0,  // front axle
  kLeft = 1,   // left wheels
  kRear = 2,   // rear axle
  kRight = 3,  // right wheels
  kNone = 4,   // not computed (no valid estimate); same values as truck::Edge
};

template <typename S>
struct StabilityMeasures {
  S min_load_ratio = S(0);
  S cop_margin_m = S(0);
  S force_angle_rad = S(0);
  TipEdge critical_edge = TipEdge::kNone;
  bool tip_over = false;
};

template <typename S>
struct StabilityMessage {
  using Value = StabilityMeasures<S>;
  static constexpr MessageSpec kSpec{"Stability", ge::kStability, 3, Sender::kEcu, 1};
  static constexpr SignalSpec kCriticalEdge{12, 3, false, 1.0, 0.0, 0.0, 4.0};
  static constexpr SignalSpec kTipOver{15, 1, false, 1.0, 0.0, 0.0, 1.0};
  static constexpr SignalSpec kMinLoadRatio{16, 16, false, 1e-4, 0.0, 0.0, 6.5535};
  static constexpr SignalSpec kCopMargin{32, 16, true, 1e-4, 0.0, -3.2768, 3.2767};
  static constexpr SignalSpec kForceAngle{48, 16, true, 1e-4, 0.0, -3.2768, 3.2767};

  static constexpr bool valid_edge(std::uint8_t e) { return e <= 4; }

  static EncodeStatus pack(const Value& v, unsigned /*frame*/, Payload& d) {
    EncodeStatus st = EncodeStatus::kOk;
    auto edge = static_cast<std::uint8_t>(v.critical_edge);
    if (!valid_edge(edge)) {
      edge = static_cast<std::uint8_t>(TipEdge::kNone);
      st = EncodeStatus::kSaturated;
    }
    put_raw(d, kCriticalEdge, edge);
    put_raw(d, kTipOver, v.tip_over ? 1 : 0);
    st = worst(st, put_physical(d, kMinLoadRatio, v.min_load_ratio));
    st = worst(st, put_physical(d, kCopMargin, v.cop_margin_m));
    st = worst(st, put_physical(d, kForceAngle, v.force_angle_rad));
    return st;
  }

  static void unpack(const Payload& d, unsigned /*frame*/, Value& v, bool& out_of_range) {
    const auto edge = static_cast<std::uint8_t>(get_raw(d, kCriticalEdge));
    if (valid_edge(edge)) {
      v.critical_edge = static_cast<TipEdge>(edge);
    } else {
      v.critical_edge = TipEdge::kNone;
      out_of_range = true;
    }
    v.tip_over = get_raw(d, kTipOver) != 0;
    v.min_load_ratio = get_physical<S>(d, kMinLoadRatio, out_of_range);
    v.cop_margin_m = get_physical<S>(d, kCopMargin, out_of_range);
    v.force_angle_rad = get_physical<S>(d, kForceAngle, out_of_range);
  }
};

}  // namespace boomrt::can
