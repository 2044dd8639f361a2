#pragma once
// The fault state machine's and the joint estimator's thresholds as a user states
// them: in seconds. Both machines count ticks; converting here, when the executive is
// configured for its period, keeps every reaction time the same at any loop rate
// (docs/config.md, [control.fault]; docs/control.md, the fault table). The defaults are the tick defaults of
// FaultConfig and EstimatorConfig at 1 kHz.
#include <cmath>
#include <cstdint>

#include "boomrt/control/fault_monitor.hpp"
#include "boomrt/control/joint_estimator.hpp"

namespace boomrt::control {

struct ReactionTimes {
  double startup_timeout_s = 2.0;     // INIT without valid input this long -> FAULT
  double init_valid_s = 0.02;         // valid input this long in a row: INIT -> RUN
  double stale_after_s = 0.01;        // RUN without valid input this long -> HOLD
  double recover_valid_s = 0.005;     // valid input this long in a row: HOLD -> RUN
  double hold_max_s = 0.5;            // HOLD this long -> FAULT
  double overrun_window_s = 1.0;      // sliding window for deadline overruns
  std::uint32_t overrun_limit = 5;    // overruns in the window -> FAULT (a count, not a time)
  double input_max_age_s = 0.0;       // a sample this old still counts as fresh (0: this tick's)
  double estimator_lost_after_s = 0.05;      // refusing samples this long without one accepted -> lost
  double estimator_reacquire_after_s = 0.005;  // no sample this long: the next one re-seeds
  double supervision_hold_s = 0.2;    // a supervision HOLD this long -> FAULT
};

// Ticks that cover `duration_s` at period `dt_s`: at least 1, rounded up (a reaction
// never comes early), saturated far above any real threshold. The 1e-9 keeps an exact
// multiple (0.01 s at 1 ms) from rounding up through floating-point noise.
inline std::uint32_t ticks_covering(double duration_s, double dt_s) {
  const double t = std::ceil(duration_s / dt_s - 1e-9);
  if (!(t >= 1.0)) return 1U;
  return t > 4.0e9 ? 4000000000U : static_cast<std::uint32_t>(t);
}

// The fault and estimator tick counts for period `dt_s`. input_max_age_s counts whole
// periods of age on top of "arrived this tick" (FaultConfig::input_max_age_ticks 1).
template <typename S, int N>
void apply_reaction_times(const ReactionTimes& r, double dt_s, FaultConfig& f, EstimatorConfig<S, N>& e) {
  f.startup_timeout_ticks = ticks_covering(r.startup_timeout_s, dt_s);
  f.init_valid_ticks = ticks_covering(r.init_valid_s, dt_s);
  f.stale_after_ticks = ticks_covering(r.stale_after_s, dt_s);
  f.recover_valid_ticks = ticks_covering(r.recover_valid_s, dt_s);
  f.hold_max_ticks = ticks_covering(r.hold_max_s, dt_s);
  f.overrun_window_ticks = ticks_covering(r.overrun_window_s, dt_s);
  f.overrun_limit = r.overrun_limit;
  const double age_periods = std::floor(r.input_max_age_s / dt_s + 1e-9);
  f.input_max_age_ticks = age_periods > 4.0e9 ? 4000000000U : 1U + static_cast<std::uint32_t>(age_periods);
  f.supervision_hold_ticks = ticks_covering(r.supervision_hold_s, dt_s);
  e.max_consecutive_rejects = ticks_covering(r.estimator_lost_after_s, dt_s);
  e.reacquire_after_missed = ticks_covering(r.estimator_reacquire_after_s, dt_s);
}

}  // namespace boomrt::control
