#pragma once
// Seeded pseudo-random numbers that are the same on every platform and standard
// library: <random>'s distributions are implementation-defined, so a sensor's noise
// would change with the libstdc++ version. SplitMix64 expands the seed (Vigna's
// recommended seeding), xoshiro256** draws, Box-Muller turns uniforms into N(0, 1).
#include <array>
#include <cmath>
#include <cstdint>

namespace boomrt::sim {

// Steele, Lea and Flood's SplitMix64 (the generator of Java's SplittableRandom).
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }

 private:
  std::uint64_t state_;
};

// Blackman and Vigna's xoshiro256** 1.0.
class Xoshiro256StarStar {
 public:
  explicit Xoshiro256StarStar(std::uint64_t seed = 1) { seed_with(seed); }

  void seed_with(std::uint64_t seed) {
    SplitMix64 sm(seed);
    for (auto& w : s_) w = sm.next();  // never all zero: SplitMix64 is a bijection of a counter
  }

  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5U, 7) * 9U;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Uniform in [0, 1) on the 2^-53 grid.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) {
    return (x << k) | (x >> (64 - k));
  }
  std::array<std::uint64_t, 4> s_{};
};

// Standard normal samples by the Box-Muller transform; the second value of each
// pair is kept for the next call.
class GaussianSource {
 public:
  explicit GaussianSource(std::uint64_t seed = 1) { seed_with(seed); }

  void seed_with(std::uint64_t seed) {
    rng_.seed_with(seed);
    have_spare_ = false;
    spare_ = 0.0;
  }

  double next() {
    if (have_spare_) {
      have_spare_ = false;
      return spare_;
    }
    constexpr double kTwoPi = 6.283185307179586;
    const double u1 = 1.0 - rng_.uniform();  // (0, 1]: log never sees 0
    const double u2 = rng_.uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(kTwoPi * u2);
    have_spare_ = true;
    return r * std::cos(kTwoPi * u2);
  }

 private:
  Xoshiro256StarStar rng_;
  double spare_ = 0.0;
  bool have_spare_ = false;
};

}  // namespace boomrt::sim
