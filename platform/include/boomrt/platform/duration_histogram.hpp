#pragma once
// A fixed-size histogram of durations in nanoseconds, log-linear like HdrHistogram:
// 1 ns bins below 128 ns, then 64 bins per power of two up to 2^41 ns (about
// 36 min). Every bin is at most 1/64 (1.56 %) of its lower edge wide, so a
// percentile read from it is within half a bin (0.78 %, or 0.5 ns) of the true
// sample. min, max, count and the mean are exact. record() is O(1) and never
// allocates: the bins are inside the object (18 KiB).
#include <array>
#include <cstddef>
#include <cstdint>

namespace boomrt::platform {

struct DistributionSummary {
  std::uint64_t count = 0;
  double min_us = 0;
  double mean_us = 0;
  double p50_us = 0;
  double p99_us = 0;
  double p999_us = 0;
  double max_us = 0;
};

class DurationHistogram {
 public:
  static constexpr unsigned kSubBits = 6;                    // 64 bins per octave
  static constexpr std::uint64_t kLinearLimitNs = 2U << kSubBits;  // 128: 1 ns bins below
  static constexpr unsigned kMaxExponent = 40;               // last octave [2^40, 2^41)
  static constexpr std::size_t kBins =
      kLinearLimitNs + (kMaxExponent - kSubBits) * (std::size_t{1} << kSubBits);
  static constexpr std::uint64_t kMaxTrackedNs = (std::uint64_t{2} << kMaxExponent) - 1;
  // Worst-case relative width of a bin (bin width / lower edge).
  static constexpr double kRelativeResolution = 1.0 / (1U << kSubBits);

  void reset() noexcept;
  void record(std::uint64_t value_ns) noexcept;

  std::uint64_t count() const noexcept { return count_; }
  std::uint64_t min_ns() const noexcept { return count_ == 0 ? 0 : min_ns_; }
  std::uint64_t max_ns() const noexcept { return max_ns_; }
  double mean_ns() const noexcept;
  // Values above kMaxTrackedNs: counted in the last bin and here (max stays exact).
  std::uint64_t saturated() const noexcept { return saturated_; }

  // Nearest-rank percentile, fraction in (0, 1]: the midpoint of the bin holding
  // the ceil(fraction * count)-th smallest sample, clamped to [min, max]. 0 when empty.
  double percentile_ns(double fraction) const noexcept;
  // Several percentiles in one walk over the bins; fractions ascending.
  void percentiles_ns(const double* fractions, double* out, std::size_t n) const noexcept;
  DistributionSummary summary_us() const noexcept;

  static std::size_t bin_of(std::uint64_t value_ns) noexcept;
  static std::uint64_t bin_lower_ns(std::size_t bin) noexcept;
  static std::uint64_t bin_width_ns(std::size_t bin) noexcept;
  std::uint64_t bin_count(std::size_t bin) const noexcept { return bins_[bin]; }

 private:
  std::array<std::uint64_t, kBins> bins_{};
  std::uint64_t count_ = 0;
  std::uint64_t sum_ns_ = 0;  // saturating: 584 years of nanoseconds before it matters
  std::uint64_t min_ns_ = UINT64_MAX;
  std::uint64_t max_ns_ = 0;
  std::uint64_t saturated_ = 0;
};

}  // namespace boomrt::platform
