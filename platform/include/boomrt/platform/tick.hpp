#pragma once
// What the periodic loop calls once per period. The loop does not know the
// executive's type: anything that implements Tick plugs in (ros2_control's
// read -> update -> write, returning a status).
#include <cstdint>

namespace boomrt::platform {

enum class TickStatus : std::uint8_t {
  kOk = 0,
  kDegraded,  // the tick ran but something was off (stale input, a dropped frame): counted
  kError,     // the tick could not do its work this period: counted, the loop runs on
  kStop,      // the tick asks the loop to return after this period
};

const char* to_string(TickStatus status) noexcept;

class Tick {
 public:
  virtual ~Tick() = default;
  Tick(const Tick&) = delete;
  Tick& operator=(const Tick&) = delete;

  // One period's work. now_us: when the loop woke (CLOCK_MONOTONIC, or the injected
  // time source); deadline_us: the absolute time the tick must end by (the next
  // release). Must not block, allocate or throw.
  virtual TickStatus tick(std::uint64_t now_us, std::uint64_t deadline_us) noexcept = 0;

  // With LoopConfig::prepare_lead_ns > 0: called that long before each release,
  // to bring the tick's code and data into the caches (and the branch predictors
  // up to date) after the sleep, so that the tick itself starts warm at the
  // release. Must not change what the next tick computes (work on a copy), block,
  // allocate or throw. Skipped when the loop woke at or after the release.
  // Default: nothing.
  virtual void prepare(std::uint64_t release_us) noexcept { static_cast<void>(release_us); }

  // Called after a tick that ended past its deadline, with the number of releases
  // the loop skipped to get back on its grid (>= 1). Lets an executive feed its
  // fault monitor (k overruns in a window -> FAULT). Default: nothing.
  virtual void on_overrun(std::uint32_t skipped_deadlines, std::uint64_t now_us) noexcept {
    static_cast<void>(skipped_deadlines);
    static_cast<void>(now_us);
  }

 protected:
  Tick() = default;
};

}  // namespace boomrt::platform
