#pragma once
// Tip status, ECU -> operator (10 Hz, with the controller status): what the ECU does
// with the last TipSetPoint. 2 frames, one alive counter per sample:
//   frame 0 (GE 0x63)  byte 1 bits 4-6 state (TipState), bit 7 the path's static
//                      margin stays at or above the warning level; byte 2 sequence
//                      of the TipSetPoint reported on; byte 3 bits 0-3 refusal
//                      (TipRefusal), bits 4-7 segments left (0..15); byte 4 bits 0-2
//                      mode (TipMode), bits 3-5 path (TipPath); bytes 5-6 the chosen
//                      shape's min load ratio, 16-bit unsigned, 1e-4, 0..1
//   frame 1 (GE 0x64)  bytes 2-3 the nearest shape's min load ratio (same scale);
//                      bytes 4-5 the chosen shape's centre-of-pressure margin and
//                      bytes 6-7 the lowest static CoP margin along the planned path,
//                      16-bit signed, 1e-3 m, -32.768..32.767 m
// An enum value TipStatus does not define is refused on encode (kRefusedValue) and
// reported on decode (kOutOfRange); the receive slot never delivers such a sample.
#include <cstdint>

#include "boomrt/can/message_codec.hpp"
#include "boomrt/can/tip_set_point.hpp"

namespace boomrt::can {

enum class TipState : std::uint8_t {
  kIdle = 0,       // no request yet
  kSearching = 1,  // the shape search runs, a few candidates a tick
  kPlanning = 2,   // the joint path's margin is checked
  kMoving = 3,     // the boom follows the path; segments_left counts down
  kArrived = 4,    // the tip is at the target (rebalance: the free joint at its best margin)
  kRefused = 5,    // the request was refused; refusal says why
};
constexpr std::uint8_t kTipStateMax = 5;

enum class TipRefusal : std::uint8_t {
  kNone = 0,
  kNotRunning = 1,        // the controller is not in RUN
  kInvalidTarget = 2,     // the request is not usable (a non-finite value)
  kBelowGround = 3,       // the tip would be below the ground
  kOutOfReach = 4,        // no boom shape reaches the tip
  kJointLimit = 5,        // every shape that reaches it is outside the joint limits
  kClearance = 6,         // every shape that reaches it comes too close to the truck
  kUnsupported = 7,       // the boom or the mode does not support this request
  kSuperseded = 8,        // a newer request replaced this one
  kReferenceRefused = 9,  // the motion's reference was refused (the envelope, the limits)
  kOverload = 10,         // the payload is over the rated capacity
  kCannotHoldTip = 11,    // rebalance: no path along the family holds the tip within its tolerance
};
constexpr std::uint8_t kTipRefusalMax = 11;

enum class TipPath : std::uint8_t {
  kNone = 0,
  kDirect = 1,             // a straight line in joint space
  kRetractFirst = 2,       // retract the telescope, move, extend
  kRetractRaiseSlew = 3,   // retract, raise or lower the booms, slew, extend
  kAlongFamily = 4,        // the tip held while the free joint moves
};
constexpr std::uint8_t kTipPathMax = 4;

constexpr const char* to_string(TipState s) {
  switch (s) {
    case TipState::kIdle: return "idle";
    case TipState::kSearching: return "searching";
    case TipState::kPlanning: return "planning";
    case TipState::kMoving: return "moving";
    case TipState::kArrived: return "arrived";
    case TipState::kRefused: return "refused";
  }
  return "?";
}

constexpr const char* to_string(TipRefusal r) {
  switch (r) {
    case TipRefusal::kNone: return "none";
    case TipRefusal::kNotRunning: return "not-running";
    case TipRefusal::kInvalidTarget: return "invalid-target";
    case TipRefusal::kBelowGround: return "below-ground";
    case TipRefusal::kOutOfReach: return "out-of-reach";
    case TipRefusal::kJointLimit: return "joint-limit";
    case TipRefusal::kClearance: return "clearance";
    case TipRefusal::kUnsupported: return "unsupported";
    case TipRefusal::kSuperseded: return "superseded";
    case TipRefusal::kReferenceRefused: return "reference-refused";
    case TipRefusal::kOverload: return "overload";
    case TipRefusal::kCannotHoldTip: return "cannot-hold-tip";
  }
  return "?";
}

constexpr const char* to_string(TipPath p) {
  switch (p) {
    case TipPath::kNone: return "none";
    case TipPath::kDirect: return "direct";
    case TipPath::kRetractFirst: return "retract-first";
    case TipPath::kRetractRaiseSlew: return "retract-raise-slew";
    case TipPath::kAlongFamily: return "along-family";
  }
  return "?";
}

template <typename S>
struct TipStatus {
  std::uint8_t sequence = 0;     // the TipSetPoint sequence reported on
  TipMode mode = TipMode::kStable;
  TipState state = TipState::kIdle;
  TipRefusal refusal = TipRefusal::kNone;
  TipPath path = TipPath::kNone;
  bool path_meets_warning = false;  // the path's static margin stays at or above the warning level
  std::uint8_t segments_left = 0;   // 0..15
  S min_load_ratio = 0;         // of the chosen shape, 0..1
  S naive_min_load_ratio = 0;   // of the nearest shape
  S cop_margin_m = 0;           // chosen shape's centre-of-pressure margin, signed
  S path_min_margin_m = 0;      // the lowest static CoP margin along the planned path, signed
};

template <typename S>
struct TipStatusMessage {
  using Value = TipStatus<S>;
  static constexpr MessageSpec kSpec{"TipStatus", ge::kTipStatus, 4, Sender::kEcu, 2};
  static constexpr bool kOutOfRangeUsable = false;
  static constexpr SignalSpec kState{12, 3, false, 1.0, 0.0, 0.0, double{kTipStateMax}};
  static constexpr SignalSpec kPathMeetsWarning{15, 1, false, 1.0, 0.0, 0.0, 1.0};
  static constexpr SignalSpec kSequence{16, 8, false, 1.0, 0.0, 0.0, 255.0};
  static constexpr SignalSpec kRefusal{24, 4, false, 1.0, 0.0, 0.0, double{kTipRefusalMax}};
  static constexpr SignalSpec kSegmentsLeft{28, 4, false, 1.0, 0.0, 0.0, 15.0};
  static constexpr SignalSpec kMode{32, 3, false, 1.0, 0.0, 0.0, double{kTipModeMax}};
  static constexpr SignalSpec kPath{35, 3, false, 1.0, 0.0, 0.0, double{kTipPathMax}};
  static constexpr SignalSpec kMinLoadRatio{40, 16, false, 1e-4, 0.0, 0.0, 1.0};
  static constexpr SignalSpec kNaiveMinLoadRatio{16, 16, false, 1e-4, 0.0, 0.0, 1.0};
  static constexpr SignalSpec kCopMargin{32, 16, true, 1e-3, 0.0, -32.768, 32.767};
  static constexpr SignalSpec kPathMinMargin{48, 16, true, 1e-3, 0.0, -32.768, 32.767};

  static EncodeStatus pack(const Value& v, unsigned k, Payload& d) {
    if (k == 1) {
      EncodeStatus st = put_physical(d, kNaiveMinLoadRatio, v.naive_min_load_ratio);
      st = worst(st, put_physical(d, kCopMargin, v.cop_margin_m));
      return worst(st, put_physical(d, kPathMinMargin, v.path_min_margin_m));
    }
    if (!put_enum(d, kState, v.state) || !put_enum(d, kRefusal, v.refusal) || !put_enum(d, kMode, v.mode) ||
        !put_enum(d, kPath, v.path)) {
      return EncodeStatus::kRefusedValue;
    }
    EncodeStatus st = EncodeStatus::kOk;
    std::uint8_t segments = v.segments_left;
    if (segments > 15U) {
      segments = 15U;
      st = EncodeStatus::kSaturated;
    }
    put_raw(d, kSegmentsLeft, segments);
    put_raw(d, kPathMeetsWarning, v.path_meets_warning ? 1 : 0);
    put_raw(d, kSequence, v.sequence);
    return worst(st, put_physical(d, kMinLoadRatio, v.min_load_ratio));
  }

  static void unpack(const Payload& d, unsigned k, Value& v, bool& out_of_range) {
    if (k == 1) {
      v.naive_min_load_ratio = get_physical<S>(d, kNaiveMinLoadRatio, out_of_range);
      v.cop_margin_m = get_physical<S>(d, kCopMargin, out_of_range);
      v.path_min_margin_m = get_physical<S>(d, kPathMinMargin, out_of_range);
      return;
    }
    // The substitutes are only what a direct decode returns; the slot drops the sample.
    v.state = get_enum(d, kState, TipState::kRefused, out_of_range);
    v.refusal = get_enum(d, kRefusal, TipRefusal::kUnsupported, out_of_range);
    v.mode = get_enum(d, kMode, TipMode::kNearest, out_of_range);
    v.path = get_enum(d, kPath, TipPath::kNone, out_of_range);
    v.segments_left = static_cast<std::uint8_t>(get_raw(d, kSegmentsLeft));
    v.path_meets_warning = get_raw(d, kPathMeetsWarning) != 0;
    v.sequence = static_cast<std::uint8_t>(get_raw(d, kSequence));
    v.min_load_ratio = get_physical<S>(d, kMinLoadRatio, out_of_range);
  }
};

}  // namespace boomrt::can
