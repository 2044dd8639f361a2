#pragma once
// The ECU's record of its state changes: when (absolute time and tick), from what to
// what, and why. Fixed size, no heap; the oldest entries are overwritten once it is
// full, and the overwrites are counted. The bus can lose the frames that announce a
// change (a bus-off lasts longer than the HOLD it causes), so the ECU keeps its own
// record for the integrator: boomrt-ecu prints it on exit, the HIL fault matrix
// judges the bus-down case from it.
#include <array>
#include <cstddef>
#include <cstdint>

#include "boomrt/control/fault_monitor.hpp"

namespace boomrt::ecu {

struct StateTransition {
  std::uint64_t time_us = 0;  // the tick's absolute time (the loop's clock)
  std::uint32_t tick = 0;     // the node's tick count, 1 = the first tick
  control::SystemState from = control::SystemState::kInit;
  control::SystemState to = control::SystemState::kInit;
  control::FaultCause cause = control::FaultCause::kNone;  // the fault's cause when `to` is FAULT
};

template <std::size_t K>
class TransitionLog {
  static_assert(K > 0, "a transition log keeps at least one entry");

 public:
  static constexpr std::size_t kCapacity = K;

  void record(const StateTransition& t) {
    entries_[next_] = t;
    next_ = (next_ + 1) % K;
    if (size_ < K) {
      ++size_;
    } else {
      ++overwritten_;
    }
    ++recorded_;
  }

  void clear() {
    next_ = 0;
    size_ = 0;
  }

  std::size_t size() const { return size_; }
  // i = 0 is the oldest entry kept; i < size().
  const StateTransition& at(std::size_t i) const { return entries_[(next_ + K - size_ + i) % K]; }
  std::uint32_t recorded() const { return recorded_; }        // every transition since power-up
  std::uint32_t overwritten() const { return overwritten_; }  // lost to the ring's size

 private:
  std::array<StateTransition, K> entries_{};
  std::size_t next_ = 0;
  std::size_t size_ = 0;
  std::uint32_t recorded_ = 0;
  std::uint32_t overwritten_ = 0;
};

}  // namespace boomrt::ecu
