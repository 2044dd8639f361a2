#pragma once
// The payload estimator's memory as a user states it: in seconds. The estimator counts
// effort samples (a forgetting factor per sample, a least effective sample count);
// converting here, for the samples' period, keeps the memory the same at any sample
// rate (docs/config.md, [control.payload]). The defaults are PayloadEstimatorConfig's
// at the 10 ms JointEfforts period.
#include <cmath>

#include "boomrt/control/payload_estimator.hpp"

namespace boomrt::control {

struct PayloadTimes {
  double memory_s = 2.0;         // forgetting time constant
  double min_data_time_s = 0.5;  // data (forgetting counted) before the estimate is valid
};

// The forgetting factor and the least effective sample count for samples `sample_s` apart.
// The effective sample count saturates at 1 / (1 - lambda), about memory / sample_s.
template <typename S, int N>
void apply_payload_times(const PayloadTimes& t, double sample_s, PayloadEstimatorConfig<S, N>& p) {
  p.forgetting = static_cast<S>(std::exp(-sample_s / t.memory_s));
  p.min_effective_updates = static_cast<S>(t.min_data_time_s / sample_s);
}

}  // namespace boomrt::control
