#pragma once
// The caller's fixed-size receive buffer, filled newest-per-id: a drain that sees
// the same identifier twice keeps only the later frame, so the control loop always
// acts on the freshest value and the buffer size bounds the work.
#include <array>
#include <cstddef>

#include "boomrt/can/frame.hpp"

namespace boomrt::hal {

struct FrameSpan {
  can::Frame* data = nullptr;
  std::size_t capacity = 0;

  template <std::size_t N>
  static FrameSpan of(std::array<can::Frame, N>& frames) noexcept {
    return FrameSpan{frames.data(), N};
  }
};

enum class MergeResult : unsigned char { kInserted, kReplaced, kNoRoom };

// Inserts frame into out[0..count) or replaces the frame of the same id and format.
MergeResult merge_newest(FrameSpan out, std::size_t& count, const can::Frame& frame) noexcept;

}  // namespace boomrt::hal
