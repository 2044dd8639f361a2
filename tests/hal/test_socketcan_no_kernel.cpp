// The SocketCAN backend's paths that need no CAN in the kernel: they must give a
// clear status, never crash, whatever the host. The frame paths run in tests/hil/.
#include <gtest/gtest.h>

#include <string>

#include "boomrt/hal/simulated_clock.hpp"
#include "boomrt/hal/socketcan_bus.hpp"

namespace {
using boomrt::can::Frame;
using boomrt::hal::CanStatus;
using boomrt::hal::SimulatedClock;
using boomrt::hal::SocketCanBus;
using boomrt::hal::SocketCanConfig;

TEST(SocketCanName, ChecksLengthAgainstIfnamsizIncludingTerminator) {
  EXPECT_EQ(SocketCanBus::check_interface_name("vcan0"), CanStatus::kOk);
  EXPECT_EQ(SocketCanBus::check_interface_name(std::string(15, 'c').c_str()), CanStatus::kOk);
  EXPECT_EQ(SocketCanBus::check_interface_name(std::string(16, 'c').c_str()), CanStatus::kNameTooLong);
  EXPECT_EQ(SocketCanBus::check_interface_name(std::string(300, 'c').c_str()), CanStatus::kNameTooLong);
  EXPECT_EQ(SocketCanBus::check_interface_name(""), CanStatus::kInvalidArgument);
  EXPECT_EQ(SocketCanBus::check_interface_name(nullptr), CanStatus::kInvalidArgument);
}

TEST(SocketCanOpen, TooLongNameIsRefusedNotTruncated) {
  SimulatedClock clock;
  SocketCanBus bus{clock};
  // "vcan0" followed by junk: a truncating copy would open vcan0's prefix by mistake.
  const std::string name = "vcan0_and_then_more";
  EXPECT_EQ(bus.open(name.c_str(), SocketCanConfig{}), CanStatus::kNameTooLong);
  EXPECT_FALSE(bus.configured());
  EXPECT_FALSE(bus.link_up());
  EXPECT_STREQ(bus.interface_name(), "");
}

TEST(SocketCanOpen, MissingInterfaceGivesAClearStatus) {
  SimulatedClock clock;
  SocketCanBus bus{clock};
  EXPECT_EQ(bus.open("boomrtnone0", SocketCanConfig{}), CanStatus::kNoSuchInterface);
  EXPECT_FALSE(bus.configured());
  EXPECT_STREQ(to_string(CanStatus::kNoSuchInterface), "no such interface");
  std::array<Frame, 4> rx{};
  std::size_t count = 7;
  EXPECT_EQ(bus.receive(rx, count), CanStatus::kNotOpen);
  EXPECT_EQ(count, 0U);
  Frame f;
  f.id = 0x18FF1080;
  f.flags = Frame::kExtended;
  f.dlc = 8;
  EXPECT_EQ(bus.send(f), CanStatus::kNotOpen);
}

TEST(SocketCanOpen, LoopbackIsNotACanInterface) {
  // Without CAN in the kernel the socket itself fails; with it, bind refuses lo.
  SimulatedClock clock;
  SocketCanBus bus{clock};
  const CanStatus st = bus.open("lo", SocketCanConfig{});
  EXPECT_TRUE(st == CanStatus::kCanUnsupported || st == CanStatus::kNotCanInterface) << to_string(st);
  EXPECT_FALSE(bus.link_up());
  EXPECT_NE(bus.last_errno(), 0);
}

TEST(SocketCanOpen, RejectsInconsistentConfiguration) {
  SimulatedClock clock;
  SocketCanBus bus{clock};
  SocketCanConfig bad;
  bad.reopen_backoff_min_us = 0;
  EXPECT_EQ(bus.open("lo", bad), CanStatus::kInvalidArgument);
  SocketCanConfig inverted;
  inverted.reopen_backoff_min_us = 2000;
  inverted.reopen_backoff_max_us = 1000;
  EXPECT_EQ(bus.open("lo", inverted), CanStatus::kInvalidArgument);
  SocketCanConfig no_budget;
  no_budget.max_frames_per_receive = 0;
  EXPECT_EQ(bus.open("lo", no_budget), CanStatus::kInvalidArgument);
}

TEST(CanStatusNames, EveryStatusHasAName) {
  for (int s = 0; s <= static_cast<int>(CanStatus::kSystemError); ++s) {
    const char* name = to_string(static_cast<CanStatus>(s));
    ASSERT_NE(name, nullptr);
    EXPECT_STRNE(name, "unknown status");
  }
}
}  // namespace
