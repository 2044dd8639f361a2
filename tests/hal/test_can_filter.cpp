#include <gtest/gtest.h>

#include "boomrt/hal/can_filter.hpp"

namespace {
using boomrt::can::Frame;
using boomrt::hal::CanFilterList;
using boomrt::hal::CanIdFilter;
using boomrt::hal::RxClass;

Frame ext(std::uint32_t id, std::uint8_t dlc) {
  Frame f;
  f.id = id;
  f.dlc = dlc;
  f.flags = Frame::kExtended;
  return f;
}

TEST(CanFilterList, RejectsOutOfRangeAndOverflow) {
  CanFilterList list;
  EXPECT_FALSE(list.add_exact(0x800, false, 8));         // wider than 11 bits
  EXPECT_FALSE(list.add_exact(0x20000000, true, 8));     // wider than 29 bits
  EXPECT_FALSE(list.add_exact(0x18FF0010, true, 9));     // dlc > 8
  EXPECT_TRUE(list.empty());
  for (std::size_t i = 0; i < CanFilterList::kMaxFilters; ++i) {
    ASSERT_TRUE(list.add_exact(static_cast<std::uint32_t>(0x18FF0000U + i), true, 8));
  }
  EXPECT_FALSE(list.add_exact(0x18FF1000, true, 8));
  EXPECT_EQ(list.size(), CanFilterList::kMaxFilters);
}

TEST(CanFilterList, MatchesIdMaskAndFormat) {
  CanFilterList list;
  ASSERT_TRUE(list.add_exact(0x18FF1080, true, 8));
  CanIdFilter any_source;  // every source address of PGN 0xFF20
  any_source.id = 0x18FF2000;
  any_source.mask = 0x1FFFFF00;
  ASSERT_TRUE(list.add(any_source));
  EXPECT_NE(list.match(ext(0x18FF1080, 8)), nullptr);
  EXPECT_EQ(list.match(ext(0x18FF1081, 8)), nullptr);
  EXPECT_EQ(list.match(ext(0x18FF20AB, 8)), &list[1]);
  Frame standard = ext(0x080, 8);
  standard.flags = 0;
  EXPECT_EQ(list.match(standard), nullptr);  // same low bits, wrong format
  Frame standard_same = ext(0x18FF1080 & 0x7FFU, 8);
  standard_same.flags = 0;
  EXPECT_EQ(list.match(standard_same), nullptr);
}

TEST(Classify, SortsEveryKind) {
  CanFilterList list;
  ASSERT_TRUE(list.add_exact(0x18FF1080, true, 8));
  ASSERT_TRUE(list.add_exact(0x18FF1180, true, CanIdFilter::kAnyDlc));
  EXPECT_EQ(classify(list, ext(0x18FF1080, 8)), RxClass::kAccept);
  EXPECT_EQ(classify(list, ext(0x18FF1080, 7)), RxClass::kWrongDlc);
  EXPECT_EQ(classify(list, ext(0x18FF1180, 3)), RxClass::kAccept);
  EXPECT_EQ(classify(list, ext(0x18FF9999, 8)), RxClass::kForeign);
  Frame rtr = ext(0x18FF1080, 8);
  rtr.flags |= Frame::kRemote;
  EXPECT_EQ(classify(list, rtr), RxClass::kRemote);
  Frame error = ext(0x40, 8);
  error.flags = Frame::kError;
  EXPECT_EQ(classify(list, error), RxClass::kError);
  EXPECT_EQ(classify(list, ext(0x18FF1080, 12)), RxClass::kMalformed);
}
}  // namespace
