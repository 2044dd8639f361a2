#pragma once
// Which of the tick's paths one tick took: a set of bits the executive and the
// EcuNode set as they go (a few ORs a tick), and the one class a tick is counted
// under (the costliest of its bits, in the order of tick_path_class()). The loop
// benchmark histograms the compute time per class; docs/runtime.md maps each path
// to what selects it and what it costs.
#include <cstdint>

namespace boomrt::ecu {

using TickPaths = std::uint16_t;

namespace tick_path {
constexpr TickPaths kSetPointAtRest = 1U << 0;    // a set point at rest: planned at once (closed form)
constexpr TickPaths kReplanSearch = 1U << 1;      // a replan in motion: a bounded share of its search
constexpr TickPaths kTransition = 1U << 2;        // a change of state (HOLD, FAULT, back to RUN)
constexpr TickPaths kTruckSeeded = 1U << 3;       // RUN entered from INIT: the ride model seeded
constexpr TickPaths kNotRunning = 1U << 4;        // INIT, HOLD or FAULT: no tracking
constexpr TickPaths kPayloadUpdate = 1U << 5;     // a fresh effort sample updated the payload estimate
constexpr TickPaths kWeighingHold = 1U << 6;      // RUN, not weighed yet: the valves hold
constexpr TickPaths kSamplesMissing = 1U << 7;    // some joint without a fresh sample: predicted
constexpr TickPaths kReacquired = 1U << 8;        // some joint re-seeded after a gap
constexpr TickPaths kAttitudeInvalid = 1U << 9;   // the tilt sensor's reading not usable
constexpr TickPaths kEnvelopeSlowing = 1U << 10;  // the envelope scaled the motion below 1
constexpr TickPaths kOverloadCheck = 1U << 11;    // overloaded: a set point's margin checked
constexpr TickPaths kTelemetry = 1U << 12;        // the EcuNode's 100 Hz slot: four more messages
constexpr TickPaths kStatus = 1U << 13;           // heartbeat and status (10 Hz or a change of state)
constexpr TickPaths kPayloadReport = 1U << 14;    // the 10 Hz payload report
constexpr TickPaths kTipWork = 1U << 15;          // one unit of a tip move's search or path check
}  // namespace tick_path

// The class a tick is counted under.
enum class TickPathClass : std::uint8_t {
  kSteady,        // RUN, tracking, none of the bits below
  kTelemetry,     // a telemetry or status slot (more frames out)
  kPayload,       // a payload estimate update
  kInputFault,    // samples missing, re-acquisition, tilt invalid, HOLD/FAULT ticks
  kTransition,    // a change of state, the ride model's seeding
  kSetPoint,      // a set point at rest, an overload check, envelope slowing
  kReplan,        // a share of a replan's search
  kTip,           // a unit of a tip move's search or path check
};
constexpr int kTickPathClasses = 8;

constexpr TickPathClass tick_path_class(TickPaths p) {
  using namespace tick_path;
  if ((p & kReplanSearch) != 0U) return TickPathClass::kReplan;
  if ((p & kTipWork) != 0U) return TickPathClass::kTip;
  if ((p & (kSetPointAtRest | kOverloadCheck | kEnvelopeSlowing)) != 0U) return TickPathClass::kSetPoint;
  if ((p & (kTransition | kTruckSeeded)) != 0U) return TickPathClass::kTransition;
  if ((p & (kSamplesMissing | kReacquired | kAttitudeInvalid | kNotRunning)) != 0U) return TickPathClass::kInputFault;
  if ((p & kPayloadUpdate) != 0U) return TickPathClass::kPayload;
  if ((p & (kTelemetry | kStatus | kPayloadReport)) != 0U) return TickPathClass::kTelemetry;
  return TickPathClass::kSteady;
}

inline const char* to_string(TickPathClass c) {
  switch (c) {
    case TickPathClass::kSteady: return "steady";
    case TickPathClass::kTelemetry: return "telemetry";
    case TickPathClass::kPayload: return "payload";
    case TickPathClass::kInputFault: return "input_fault";
    case TickPathClass::kTransition: return "transition";
    case TickPathClass::kSetPoint: return "set_point";
    case TickPathClass::kReplan: return "replan";
    case TickPathClass::kTip: return "tip";
  }
  return "?";
}

}  // namespace boomrt::ecu
