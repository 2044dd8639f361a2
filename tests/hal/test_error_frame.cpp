#include <gtest/gtest.h>

#include "boomrt/hal/error_frame.hpp"

namespace {
using boomrt::can::Frame;
using boomrt::hal::CanCounters;
namespace err = boomrt::hal::err;

Frame error_frame(std::uint32_t classes) {
  Frame f;
  f.id = classes;
  f.dlc = 8;
  f.flags = Frame::kError;
  return f;
}

TEST(ErrorFrame, CountsEachClassAndTracksBusOff) {
  CanCounters c;
  bool bus_off = false;
  count_error_frame(error_frame(err::kController | err::kProtocol), c, bus_off);
  EXPECT_EQ(c.err_frames, 1U);
  EXPECT_EQ(c.err_controller, 1U);
  EXPECT_EQ(c.err_protocol, 1U);
  EXPECT_FALSE(bus_off);
  count_error_frame(error_frame(err::kBusOff), c, bus_off);
  EXPECT_TRUE(bus_off);
  EXPECT_EQ(c.err_bus_off, 1U);
  count_error_frame(error_frame(err::kRestarted), c, bus_off);
  EXPECT_FALSE(bus_off);
  EXPECT_EQ(c.err_restarted, 1U);
  count_error_frame(error_frame(err::kAllClasses), c, bus_off);
  EXPECT_EQ(c.err_frames, 4U);
  EXPECT_EQ(c.err_tx_timeout, 1U);
  EXPECT_EQ(c.err_lost_arbitration, 1U);
  EXPECT_EQ(c.err_transceiver, 1U);
  EXPECT_EQ(c.err_no_ack, 1U);
  EXPECT_EQ(c.err_bus_error, 1U);
  EXPECT_FALSE(bus_off);  // bus-off and restarted in one frame: restarted wins, it comes after
}

TEST(ErrorFrame, IgnoresDataFrames) {
  CanCounters c;
  bool bus_off = false;
  Frame data;
  data.id = err::kBusOff;
  data.flags = Frame::kExtended;
  count_error_frame(data, c, bus_off);
  EXPECT_EQ(c.err_frames, 0U);
  EXPECT_FALSE(bus_off);
}
}  // namespace
