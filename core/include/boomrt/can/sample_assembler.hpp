#pragma once
// Collects the frames of a multi-frame message into one sample. The frames of one
// sample share their alive counter; a sample is complete when every frame has
// arrived with the same counter. A frame with another counter starts a new
// sample and the unfinished one is counted as incomplete (never delivered mixed).
#include <cstdint>

namespace boomrt::can {

struct SampleCounters {
  std::uint32_t complete = 0;
  std::uint32_t incomplete = 0;   // abandoned when a newer sample began
};

template <unsigned kFrames>
class SampleAssembler {
  static_assert(kFrames >= 1 && kFrames <= 16, "frame count");

 public:
  static constexpr std::uint32_t kAllFrames = (1U << kFrames) - 1U;

  // A usable frame `frame_index` with `counter`; true when it completes a sample.
  bool add(unsigned frame_index, std::uint8_t counter) {
    if (frame_index >= kFrames) return false;
    if (seen_ != 0 && counter != counter_) {
      ++counters_.incomplete;
      seen_ = 0;
    }
    counter_ = counter;
    seen_ |= 1U << frame_index;
    if (seen_ == kAllFrames) {
      seen_ = 0;
      ++counters_.complete;
      return true;
    }
    return false;
  }

  void reset() { seen_ = 0; }
  std::uint32_t frames_seen_mask() const { return seen_; }
  std::uint8_t counter() const { return counter_; }
  const SampleCounters& counters() const { return counters_; }

 private:
  std::uint32_t seen_ = 0;
  std::uint8_t counter_ = 0;
  SampleCounters counters_{};
};

}  // namespace boomrt::can
