#pragma once
// Supervision of the control loop: the controller must say when it cannot do what it
// is asked. A joint whose measured state stays off its reference by more than
// tracking_error_max for tracking_time_s, or an effort held at its limit for
// saturation_time_s, raises a cause (kTrackingLost, kEffortSaturated) that the fault
// state machine turns into HOLD at once and a latched FAULT after its
// supervision_hold_ticks (fault_monitor.hpp). Only while running: in INIT, HOLD and
// FAULT the valves hold the boom and nothing tracks. Times are in seconds, converted
// to ticks when configured. Fixed cost: one pass over the joints.
#include <cmath>
#include <cstdint>
#include <limits>

#include "boomrt/control/fault_monitor.hpp"
#include "boomrt/control/joint_mask.hpp"
#include "boomrt/dynamics/types.hpp"

namespace boomrt::control {

template <typename S, int N>
struct SupervisionConfig {
  // Largest tolerated |reference - estimate| [rad] or [m]; infinity switches it off.
  VecN<S, N> tracking_error_max = VecN<S, N>::Constant(std::numeric_limits<S>::infinity());
  S tracking_time_s = S(0.5);    // that long off the reference -> kTrackingLost
  S saturation_time_s = S(1.0);  // that long at the effort limit -> kEffortSaturated
};

enum class SupervisionConfigError : unsigned char { kOk, kBadBound, kBadTime };

inline const char* to_string(SupervisionConfigError e) {
  switch (e) {
    case SupervisionConfigError::kOk: return "ok";
    case SupervisionConfigError::kBadBound: return "supervision tracking_error_max must be > 0 (inf: off)";
    case SupervisionConfigError::kBadTime: return "supervision times must be finite and > 0";
  }
  return "unknown supervision config error";
}

template <typename S, int N>
SupervisionConfigError validate(const SupervisionConfig<S, N>& c) {
  for (int i = 0; i < N; ++i) {
    if (std::isnan(c.tracking_error_max[i]) || !(c.tracking_error_max[i] > S(0))) {
      return SupervisionConfigError::kBadBound;
    }
  }
  const bool times_ok = std::isfinite(c.tracking_time_s) && c.tracking_time_s > S(0) &&
                        std::isfinite(c.saturation_time_s) && c.saturation_time_s > S(0);
  return times_ok ? SupervisionConfigError::kOk : SupervisionConfigError::kBadTime;
}

struct SupervisionCounters {
  std::uint32_t tracking_lost = 0;     // causes raised
  std::uint32_t effort_saturated = 0;
};

template <typename S, int N>
class Supervisor {
 public:
  SupervisionConfigError configure(const SupervisionConfig<S, N>& c, S dt_s) {
    const SupervisionConfigError e = validate(c);
    if (e != SupervisionConfigError::kOk) return e;
    if (!(dt_s > S(0)) || !std::isfinite(dt_s)) return SupervisionConfigError::kBadTime;
    config_ = c;
    tracking_ticks_ = ticks(c.tracking_time_s, dt_s);
    saturation_ticks_ = ticks(c.saturation_time_s, dt_s);
    reset();
    return e;
  }

  void reset() {
    off_ticks_ = 0;
    saturated_ticks_ = 0;
  }

  // One tick: the cause to raise (kNone while the loop does what it is asked).
  FaultCause step(const VecN<S, N>& reference_q, const VecN<S, N>& estimate_q, JointMask saturated, bool running) {
    bool off = false;
    for (int i = 0; i < N; ++i) off |= std::fabs(reference_q[i] - estimate_q[i]) > config_.tracking_error_max[i];
    off_ticks_ = running && off ? off_ticks_ + 1U : 0U;
    saturated_ticks_ = running && saturated != 0U ? saturated_ticks_ + 1U : 0U;
    const bool lost = off_ticks_ >= tracking_ticks_;
    const bool stuck = saturated_ticks_ >= saturation_ticks_;
    counters_.tracking_lost += static_cast<std::uint32_t>(lost);
    counters_.effort_saturated += static_cast<std::uint32_t>(stuck && !lost);
    if (lost | stuck) reset();  // raised once; the state machine holds from here
    return lost ? FaultCause::kTrackingLost : (stuck ? FaultCause::kEffortSaturated : FaultCause::kNone);
  }

  std::uint32_t tracking_ticks() const { return tracking_ticks_; }
  std::uint32_t saturation_ticks() const { return saturation_ticks_; }
  const SupervisionCounters& counters() const { return counters_; }

 private:
  // In S, not control::ticks_covering: that widens a float's time and period to double
  // and rounds some up a tick (0.017 s at 1 ms: 18, not 17); in double both agree.
  static std::uint32_t ticks(S seconds, S dt_s) {
    const S n = std::ceil(seconds / dt_s - S(1e-9));
    return n < S(1) ? 1U : (n > S(4.0e9) ? 4000000000U : static_cast<std::uint32_t>(n));
  }

  SupervisionConfig<S, N> config_{};
  std::uint32_t tracking_ticks_ = 1;
  std::uint32_t saturation_ticks_ = 1;
  std::uint32_t off_ticks_ = 0;
  std::uint32_t saturated_ticks_ = 0;
  SupervisionCounters counters_{};
};

}  // namespace boomrt::control
