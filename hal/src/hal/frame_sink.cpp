#include "boomrt/hal/frame_sink.hpp"

namespace boomrt::hal {

MergeResult merge_newest(FrameSpan out, std::size_t& count, const can::Frame& frame) noexcept {
  const std::uint8_t format = frame.flags & can::Frame::kExtended;
  // Linear search: buffers hold one slot per boomrt message id (tens), so this is
  // cheaper than hashing and its cost is bounded by the buffer the caller chose.
  for (std::size_t i = 0; i < count; ++i) {
    if (out.data[i].id == frame.id && (out.data[i].flags & can::Frame::kExtended) == format) {
      out.data[i] = frame;
      return MergeResult::kReplaced;
    }
  }
  if (count >= out.capacity) return MergeResult::kNoRoom;
  out.data[count++] = frame;
  return MergeResult::kInserted;
}

}  // namespace boomrt::hal
