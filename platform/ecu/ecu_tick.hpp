#pragma once
// The ECU's tick: read -> update -> write each period (ros2_control).
//   read:   drain the CAN bus, dispatch every frame (decode, E2E checks), poll the
//           joint-position sample
//   update: executive_step() -- THE ONE PLACE WHERE THE EXECUTIVE PLUGS IN
//   write:  encode and send what the executive asked for
// Everything is allocated in the constructor; tick() makes no allocation.
#include <array>
#include <cstdint>

#include "boomrt/can/rx_dispatcher.hpp"
#include "boomrt/core/boom.hpp"
#include "boomrt/hal/can_bus.hpp"
#include "boomrt/platform/tick.hpp"

namespace boomrt::ecu {

constexpr int kJoints = 5;
using Set = can::MessageSet<double, kJoints>;

// What the executive sees each period.
struct EcuInputs {
  std::uint64_t now_us = 0;
  std::uint64_t deadline_us = 0;
  bool positions_fresh = false;     // a complete, E2E-checked sample arrived this period
  bool positions_timed_out = false;  // no usable sample within the receiver's timeout
  bool have_positions = false;      // some sample has arrived since start
  VecN<double, kJoints> q = VecN<double, kJoints>::Zero();  // last sample [rad | m]
  std::uint32_t overruns_since_last = 0;  // releases the loop skipped since the previous period
  std::uint32_t overruns_total = 0;       // monotonic (wraps at 2^32 like its CAN signal)
};

// What the executive asks the write phase to send.
struct EcuOutputs {
  bool send_cg_wrench = false;
  can::CgWrench<double> cg_wrench{};
  bool send_heartbeat = false;
  can::Heartbeat heartbeat{};
  bool send_status = false;
  can::ControllerStatus status{};
  bool send_joint_commands = false;  // the placeholder never actuates
  can::JointCommands<double, kJoints> joint_commands{};
};

// The executive's state. The placeholder holds the boom model for a gravity
// wrench; the lead's executive (estimator, RNE, truck, controller, fault machine)
// replaces this struct and executive_step().
struct EcuExecutive {
  Model<double, kJoints> model{};
  Data<double, kJoints> data{};
  std::uint64_t last_wrench_us = 0;
  std::uint64_t last_heartbeat_us = 0;
  std::uint64_t start_us = 0;
  bool started = false;
};

// One period of the controller. PLACEHOLDER until the executive lands: it never
// commands the joints (no actuation); it publishes the boom's static CG wrench at
// the measured pose at 100 Hz, and at 10 Hz a heartbeat in state INIT and the
// controller status (mode INIT, the loop's overrun count).
platform::TickStatus executive_step(EcuExecutive& ex, const EcuInputs& in, EcuOutputs& out) noexcept;

struct EcuTickCounters {
  std::uint64_t frames_received = 0;
  std::uint64_t receive_errors = 0;  // CanStatus other than kOk from receive()
  std::uint64_t send_errors = 0;     // dropped frames (counted by the HAL too)
  std::uint64_t encode_errors = 0;
  std::uint64_t stale_periods = 0;   // positions timed out
};

class EcuTick final : public platform::Tick {
 public:
  EcuTick(hal::CanBus& bus, EcuExecutive& executive, const can::CanAddressing& addressing,
          std::uint64_t now_us) noexcept;

  platform::TickStatus tick(std::uint64_t now_us, std::uint64_t deadline_us) noexcept override;
  void on_overrun(std::uint32_t skipped_deadlines, std::uint64_t now_us) noexcept override;

  const EcuTickCounters& counters() const noexcept { return counters_; }
  const can::RxDispatcher<double, kJoints>& dispatcher() const noexcept { return rx_; }

 private:
  void write(const EcuOutputs& out) noexcept;

  hal::CanBus& bus_;
  EcuExecutive& executive_;
  can::CanAddressing addressing_;
  can::RxDispatcher<double, kJoints> rx_{};
  std::array<can::Frame, 32> frames_{};
  EcuInputs inputs_{};
  EcuOutputs outputs_{};
  std::uint8_t wrench_counter_ = 0;
  std::uint8_t heartbeat_counter_ = 0;
  std::uint8_t command_counter_ = 0;
  std::uint8_t status_counter_ = 0;
  std::uint32_t pending_overruns_ = 0;
  std::uint32_t overruns_total_ = 0;
  EcuTickCounters counters_{};
};

}  // namespace boomrt::ecu
