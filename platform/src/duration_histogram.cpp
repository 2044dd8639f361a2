#include "boomrt/platform/duration_histogram.hpp"

#include <cmath>

namespace boomrt::platform {

namespace {
unsigned floor_log2(std::uint64_t v) { return 63U - static_cast<unsigned>(__builtin_clzll(v)); }
constexpr std::uint64_t kSubBins = std::uint64_t{1} << DurationHistogram::kSubBits;
}  // namespace

void DurationHistogram::reset() noexcept {
  bins_.fill(0);
  count_ = 0;
  sum_ns_ = 0;
  min_ns_ = UINT64_MAX;
  max_ns_ = 0;
  saturated_ = 0;
}

std::size_t DurationHistogram::bin_of(std::uint64_t value_ns) noexcept {
  if (value_ns < kLinearLimitNs) return static_cast<std::size_t>(value_ns);
  if (value_ns > kMaxTrackedNs) return kBins - 1;
  const unsigned e = floor_log2(value_ns);  // kSubBits + 1 .. kMaxExponent
  const std::uint64_t sub = (value_ns >> (e - kSubBits)) - kSubBins;  // 0..63
  return static_cast<std::size_t>(kLinearLimitNs + (e - kSubBits - 1) * kSubBins + sub);
}

std::uint64_t DurationHistogram::bin_lower_ns(std::size_t bin) noexcept {
  if (bin < kLinearLimitNs) return bin;
  const std::uint64_t k = bin - kLinearLimitNs;
  const unsigned e = static_cast<unsigned>(k / kSubBins) + kSubBits + 1;
  const std::uint64_t sub = k % kSubBins;
  return (kSubBins + sub) << (e - kSubBits);
}

std::uint64_t DurationHistogram::bin_width_ns(std::size_t bin) noexcept {
  if (bin < kLinearLimitNs) return 1;
  const unsigned e = static_cast<unsigned>((bin - kLinearLimitNs) / kSubBins) + kSubBits + 1;
  return std::uint64_t{1} << (e - kSubBits);
}

void DurationHistogram::record(std::uint64_t value_ns) noexcept {
  ++bins_[bin_of(value_ns)];
  if (value_ns > kMaxTrackedNs) ++saturated_;
  ++count_;
  sum_ns_ = (UINT64_MAX - sum_ns_ < value_ns) ? UINT64_MAX : sum_ns_ + value_ns;
  if (value_ns < min_ns_) min_ns_ = value_ns;
  if (value_ns > max_ns_) max_ns_ = value_ns;
}

double DurationHistogram::mean_ns() const noexcept {
  return count_ == 0 ? 0.0 : static_cast<double>(sum_ns_) / static_cast<double>(count_);
}

double DurationHistogram::percentile_ns(double fraction) const noexcept {
  double out = 0;
  percentiles_ns(&fraction, &out, 1);
  return out;
}

void DurationHistogram::percentiles_ns(const double* fractions, double* out, std::size_t n) const noexcept {
  const double lo = static_cast<double>(min_ns());
  const double hi = static_cast<double>(max_ns_);
  std::size_t k = 0;
  // Empty histogram, f <= 0 and f >= 1 need no walk.
  for (std::size_t i = 0; i < n; ++i) {
    if (count_ == 0) out[i] = 0.0;
    else if (!(fractions[i] > 0.0)) out[i] = lo;
    else if (fractions[i] >= 1.0) out[i] = hi;
  }
  if (count_ == 0) return;
  while (k < n && !(fractions[k] > 0.0)) ++k;
  std::uint64_t seen = 0;
  for (std::size_t b = 0; b < kBins && k < n && fractions[k] < 1.0; ++b) {
    seen += bins_[b];
    // Nearest rank: the ceil(fraction * n)-th smallest sample (1-based).
    while (k < n && fractions[k] < 1.0) {
      const double r = std::ceil(fractions[k] * static_cast<double>(count_));
      std::uint64_t rank = r < 1.0 ? 1 : static_cast<std::uint64_t>(r);
      if (rank > count_) rank = count_;
      if (seen < rank) break;
      const double mid = static_cast<double>(bin_lower_ns(b)) + static_cast<double>(bin_width_ns(b) - 1) / 2.0;
      out[k] = mid < lo ? lo : (mid > hi ? hi : mid);
      ++k;
    }
  }
}

DistributionSummary DurationHistogram::summary_us() const noexcept {
  DistributionSummary s;
  const double fractions[3] = {0.50, 0.99, 0.999};
  double p[3] = {0, 0, 0};
  percentiles_ns(fractions, p, 3);
  s.count = count_;
  s.min_us = static_cast<double>(min_ns()) / 1000.0;
  s.mean_us = mean_ns() / 1000.0;
  s.p50_us = p[0] / 1000.0;
  s.p99_us = p[1] / 1000.0;
  s.p999_us = p[2] / 1000.0;
  s.max_us = static_cast<double>(max_ns_) / 1000.0;
  return s;
}

}  // namespace boomrt::platform
