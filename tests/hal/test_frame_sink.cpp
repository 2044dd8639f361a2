#include <gtest/gtest.h>

#include "boomrt/hal/frame_sink.hpp"

namespace {
using boomrt::can::Frame;
using boomrt::hal::FrameSpan;
using boomrt::hal::MergeResult;

Frame frame(std::uint32_t id, std::uint8_t value, bool extended = true) {
  Frame f;
  f.id = id;
  f.dlc = 1;
  f.flags = extended ? Frame::kExtended : 0;
  f.data[0] = value;
  return f;
}

TEST(MergeNewest, KeepsTheLatestFramePerIdAndFormat) {
  std::array<Frame, 3> buf{};
  std::size_t count = 0;
  const FrameSpan out = FrameSpan::of(buf);
  EXPECT_EQ(merge_newest(out, count, frame(0x100, 1)), MergeResult::kInserted);
  EXPECT_EQ(merge_newest(out, count, frame(0x200, 2)), MergeResult::kInserted);
  EXPECT_EQ(merge_newest(out, count, frame(0x100, 3)), MergeResult::kReplaced);
  EXPECT_EQ(merge_newest(out, count, frame(0x100, 4, false)), MergeResult::kInserted);  // 11-bit 0x100 is another id
  EXPECT_EQ(merge_newest(out, count, frame(0x300, 5)), MergeResult::kNoRoom);
  EXPECT_EQ(merge_newest(out, count, frame(0x200, 6)), MergeResult::kReplaced);  // full, but known id still updates
  ASSERT_EQ(count, 3U);
  EXPECT_EQ(buf[0].id, 0x100U);
  EXPECT_EQ(buf[0].data[0], 3);
  EXPECT_EQ(buf[1].data[0], 6);
  EXPECT_FALSE(buf[2].extended());
  EXPECT_EQ(buf[2].data[0], 4);
}

TEST(MergeNewest, ZeroCapacityTakesNothing) {
  std::size_t count = 0;
  EXPECT_EQ(merge_newest(FrameSpan{nullptr, 0}, count, frame(1, 1)), MergeResult::kNoRoom);
  EXPECT_EQ(count, 0U);
}
}  // namespace
