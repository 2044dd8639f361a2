// The candump -L line of every kind of frame, as candump itself writes it (can-utils
// lib.c: 3 hex digits for a standard id, 8 for an extended one or an error frame
// with CAN_ERR_FLAG, 'R' for a remote request, upper-case data bytes).
#include <gtest/gtest.h>

#include "boomrt/sim/candump_log.hpp"

namespace {
using boomrt::can::Frame;
using boomrt::cli::candump_line;

Frame frame(std::uint32_t id, std::uint8_t flags, std::uint8_t dlc, std::uint64_t t_us) {
  Frame f;
  f.id = id;
  f.flags = flags;
  f.dlc = dlc;
  for (std::uint8_t i = 0; i < dlc; ++i) f.data[i] = static_cast<std::uint8_t>(0xA0 + i);
  f.timestamp_us = t_us;
  return f;
}

TEST(CandumpLine, ExtendedFrameHasEightHexDigitsAndMicroseconds) {
  EXPECT_EQ(candump_line(frame(0x18FF2080, Frame::kExtended, 3, 1234567890123ULL), "can0"),
            "(1234567.890123) can0 18FF2080#A0A1A2");
}

TEST(CandumpLine, StandardFrameHasThreeHexDigits) {
  EXPECT_EQ(candump_line(frame(0x7B, 0, 1, 1000000), "vcan0"), "(1.000000) vcan0 07B#A0");
}

TEST(CandumpLine, EmptyRemoteAndErrorFrames) {
  EXPECT_EQ(candump_line(frame(0x123, 0, 0, 5), "can0"), "(0.000005) can0 123#");
  EXPECT_EQ(candump_line(frame(0x123, Frame::kRemote, 0, 5), "can0"), "(0.000005) can0 123#R");
  EXPECT_EQ(candump_line(frame(0x4, Frame::kError, 8, 5), "can0"), "(0.000005) can0 20000004#A0A1A2A3A4A5A6A7");
}

}  // namespace
