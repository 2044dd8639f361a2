#pragma once
// A time source the test drives: sleep_until jumps the clock to the wake time plus
// an injected wake-up latency; ticks advance it by their "compute time". Records
// every sleep target in a fixed array (no allocation, for the no-alloc test).
#include <array>
#include <cstddef>
#include <cstdint>

#include "boomrt/platform/time_source.hpp"

namespace boomrt::test {

class FakeTimeSource final : public platform::TimeSource {
 public:
  static constexpr std::size_t kRecorded = 64;

  std::uint64_t now_ns() noexcept override { return now_ns_; }

  platform::SleepStatus sleep_until_ns(std::uint64_t wake_ns) noexcept override {
    if (sleeps_ < kRecorded) targets_[sleeps_] = wake_ns;
    ++sleeps_;
    if (interrupt_next_ > 0) {  // a signal during the sleep: time passes, the target is not reached
      --interrupt_next_;
      now_ns_ += 10;
      return platform::SleepStatus::kInterrupted;
    }
    if (wake_ns > now_ns_) now_ns_ = wake_ns;
    now_ns_ += next_latency_ns_ != 0 ? next_latency_ns_ : latency_ns_;
    next_latency_ns_ = 0;
    return platform::SleepStatus::kOk;
  }

  // A busy-wait takes no time of its own on the fake clock: it jumps to the target.
  void spin_until_ns(std::uint64_t wake_ns) noexcept override {
    ++spins_;
    if (wake_ns > now_ns_) now_ns_ = wake_ns;
  }

  void advance(std::uint64_t ns) noexcept { now_ns_ += ns; }
  void set_now(std::uint64_t ns) noexcept { now_ns_ = ns; }
  void set_latency(std::uint64_t ns) noexcept { latency_ns_ = ns; }
  void set_next_latency(std::uint64_t ns) noexcept { next_latency_ns_ = ns; }
  void interrupt_next_sleeps(unsigned n) noexcept { interrupt_next_ = n; }

  std::size_t sleeps() const noexcept { return sleeps_; }
  std::size_t spins() const noexcept { return spins_; }
  std::uint64_t sleep_target(std::size_t i) const noexcept { return targets_[i]; }

 private:
  std::uint64_t now_ns_ = 0;
  std::uint64_t latency_ns_ = 0;
  std::uint64_t next_latency_ns_ = 0;
  unsigned interrupt_next_ = 0;
  std::array<std::uint64_t, kRecorded> targets_{};
  std::size_t sleeps_ = 0;
  std::size_t spins_ = 0;
};

}  // namespace boomrt::test
