// Histogram percentiles against a sorted reference (nearest rank) on random data,
// within half a bin; bin geometry; exact min, max and mean.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "boomrt/platform/duration_histogram.hpp"

namespace boomrt::platform {
namespace {

using H = DurationHistogram;

std::uint64_t nearest_rank(const std::vector<std::uint64_t>& sorted, double fraction) {
  const auto n = static_cast<double>(sorted.size());
  auto rank = static_cast<std::size_t>(std::ceil(fraction * n));
  if (rank < 1) rank = 1;
  return sorted[rank - 1];
}

TEST(DurationHistogram, BinsCoverEveryValueWithBoundedWidth) {
  std::mt19937_64 rng(3);
  for (int i = 0; i < 200000; ++i) {
    const std::uint64_t v = rng() >> (rng() % 64);  // every magnitude
    const std::size_t b = H::bin_of(v);
    ASSERT_LT(b, H::kBins);
    if (v > H::kMaxTrackedNs) {
      EXPECT_EQ(b, H::kBins - 1);
      continue;
    }
    const std::uint64_t lo = H::bin_lower_ns(b), w = H::bin_width_ns(b);
    ASSERT_LE(lo, v) << v;
    ASSERT_LT(v, lo + w) << v;
    if (lo >= H::kLinearLimitNs) {
      EXPECT_LE(static_cast<double>(w) / static_cast<double>(lo), H::kRelativeResolution);
    } else {
      EXPECT_EQ(w, 1U);
    }
  }
  // Bins tile the line: each one starts where the previous ended.
  for (std::size_t b = 1; b < H::kBins; ++b) {
    ASSERT_EQ(H::bin_lower_ns(b), H::bin_lower_ns(b - 1) + H::bin_width_ns(b - 1)) << b;
  }
  EXPECT_EQ(H::bin_lower_ns(H::kBins - 1) + H::bin_width_ns(H::kBins - 1) - 1, H::kMaxTrackedNs);
}

TEST(DurationHistogram, PercentilesMatchSortedReferenceWithinHalfABin) {
  std::mt19937_64 rng(11);
  // Log-normal around 3 us with a heavy tail, like wake-up latency; plus a few 1 ns values.
  std::lognormal_distribution<double> d(std::log(3000.0), 1.2);
  for (int trial = 0; trial < 5; ++trial) {
    H h;
    std::vector<std::uint64_t> v;
    const int n = 20000 + 17 * trial;
    for (int i = 0; i < n; ++i) {
      const auto x = i % 997 == 0 ? std::uint64_t{1} : static_cast<std::uint64_t>(d(rng));
      v.push_back(x);
      h.record(x);
    }
    std::sort(v.begin(), v.end());
    for (double f : {0.01, 0.25, 0.5, 0.9, 0.99, 0.999}) {
      const std::uint64_t ref = nearest_rank(v, f);
      const double half_bin = static_cast<double>(H::bin_width_ns(H::bin_of(ref))) / 2.0;
      EXPECT_NEAR(h.percentile_ns(f), static_cast<double>(ref), half_bin) << "fraction " << f;
    }
    EXPECT_EQ(h.count(), v.size());
    EXPECT_EQ(h.min_ns(), v.front());
    EXPECT_EQ(h.max_ns(), v.back());
    double sum = 0;
    for (std::uint64_t x : v) sum += static_cast<double>(x);
    EXPECT_NEAR(h.mean_ns(), sum / static_cast<double>(v.size()), 1e-9 * sum);
    EXPECT_DOUBLE_EQ(h.percentile_ns(1.0), static_cast<double>(v.back()));
    // One walk for several gives the same as one walk each.
    const double fr[5] = {0.0, 0.5, 0.99, 0.999, 1.0};
    double many[5] = {};
    h.percentiles_ns(fr, many, 5);
    for (int i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(many[i], h.percentile_ns(fr[i])) << fr[i];
    EXPECT_DOUBLE_EQ(many[0], static_cast<double>(v.front()));
  }
}

TEST(DurationHistogram, SmallIntegersAreExact) {
  H h;
  for (std::uint64_t x = 1; x <= 100; ++x) h.record(x);
  EXPECT_DOUBLE_EQ(h.percentile_ns(0.5), 50.0);
  EXPECT_DOUBLE_EQ(h.percentile_ns(0.99), 99.0);
  const DistributionSummary s = h.summary_us();
  EXPECT_EQ(s.count, 100U);
  EXPECT_DOUBLE_EQ(s.min_us, 0.001);
  EXPECT_DOUBLE_EQ(s.max_us, 0.1);
  EXPECT_DOUBLE_EQ(s.mean_us, 0.0505);
}

TEST(DurationHistogram, EmptyIsAllZeroAndResetClears) {
  H h;
  EXPECT_EQ(h.summary_us().count, 0U);
  EXPECT_DOUBLE_EQ(h.percentile_ns(0.99), 0.0);
  EXPECT_EQ(h.min_ns(), 0U);
  h.record(12345);
  h.reset();
  EXPECT_EQ(h.count(), 0U);
  EXPECT_EQ(h.max_ns(), 0U);
  EXPECT_EQ(h.bin_count(H::bin_of(12345)), 0U);
}

TEST(DurationHistogram, ValuesBeyondTheRangeAreCountedNotLost) {
  H h;
  h.record(H::kMaxTrackedNs + 5);
  h.record(10);
  EXPECT_EQ(h.saturated(), 1U);
  EXPECT_EQ(h.count(), 2U);
  EXPECT_EQ(h.max_ns(), H::kMaxTrackedNs + 5);
  EXPECT_DOUBLE_EQ(h.percentile_ns(1.0), static_cast<double>(H::kMaxTrackedNs + 5));
}

}  // namespace
}  // namespace boomrt::platform
