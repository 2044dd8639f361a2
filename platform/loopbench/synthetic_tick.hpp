#pragma once
// The loop benchmark's tick until the executive replaces it: the work of one
// controller cycle on the default 5-joint boom, with real CAN frames.
//   sensor node: joint positions of a smooth trajectory -> 3 E2E-protected frames
//   ECU node:    receive, dispatch (decode, CRC, alive counter), poll the sample,
//                RNE with the trajectory's velocities and accelerations, mount and
//                CG wrench, mass matrix; CG wrench -> 2 frames
//   monitor node: receives and decodes the CG wrench (the round trip's far end)
// Decoded values are checked against what was sent; a mismatch or a missing sample
// makes the tick kDegraded and is counted. No heap after init().
#include "boomrt/ecu/executive.hpp"
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "boomrt/can/rx_dispatcher.hpp"
#include "boomrt/config/machine_config.hpp"
#include "boomrt/core/boom.hpp"
#include "boomrt/hal/in_process_bus.hpp"
#include "boomrt/platform/tick.hpp"

namespace boomrt::loopbench {

struct SyntheticTickCounters {
  std::uint64_t ticks = 0;
  std::uint64_t samples_decoded = 0;      // complete joint-position samples at the ECU
  std::uint64_t samples_missing = 0;      // ticks without a fresh sample
  std::uint64_t position_mismatches = 0;  // decoded position off by more than the 1e-6 quantum
  std::uint64_t wrenches_decoded = 0;     // complete CG wrench samples at the monitor
  std::uint64_t wrench_mismatches = 0;    // decoded wrench off by more than half its quantum
  std::uint64_t send_failures = 0;
  std::uint64_t encode_failures = 0;
};

class SyntheticTick final : public platform::Tick {
 public:
  static constexpr int kJoints = 5;
  using Set = can::MessageSet<double, kJoints>;

  SyntheticTick() noexcept;

  // Builds the model and attaches the three nodes; false and error set on failure.
  bool init(const config::MachineConfig<kJoints>& cfg, double period_s, std::string& error);

  platform::TickStatus tick(std::uint64_t now_us, std::uint64_t deadline_us) noexcept override;

  const SyntheticTickCounters& counters() const noexcept { return counters_; }
  // Keeps the optimiser from discarding the dynamics: a sum over every output.
  double checksum() const noexcept { return checksum_; }

 private:
  void trajectory(double t_s, VecN<double, kJoints>& q, VecN<double, kJoints>& qd,
                  VecN<double, kJoints>& qdd) const noexcept;

  Model<double, kJoints> model_{};
  truck::TruckModel<double> truck_{};
  ecu::Executive<double, kJoints> executive_{};
  ecu::TickInput<double, kJoints> exec_in_{};
  ecu::TickOutput<double, kJoints> exec_out_{};
  std::array<double, kJoints> mid_{}, amplitude_{}, omega_{};
  double period_s_ = 1e-3;

  // The bus stamps frames with the loop's time, so the run is the same on a fake clock.
  class TickClock final : public hal::Clock {
   public:
    std::uint64_t now_us() const noexcept override { return now_us_; }
    std::uint64_t now_us_ = 0;
  };
  TickClock clock_{};
  bool receivers_configured_ = false;
  hal::InProcessBus bus_;
  can::CanAddressing addressing_{};
  // Constructed in place by init() with their filters (std::optional: no heap).
  std::optional<hal::InProcessNode> sensor_;
  std::optional<hal::InProcessNode> ecu_;
  std::optional<hal::InProcessNode> monitor_;
  can::RxDispatcher<double, kJoints> ecu_rx_{};
  can::RxDispatcher<double, kJoints> monitor_rx_{};
  std::array<can::Frame, 16> rx_frames_{};
  std::uint8_t position_counter_ = 0;
  std::uint8_t wrench_counter_ = 0;
  std::uint64_t tick_index_ = 0;
  SyntheticTickCounters counters_{};
  double checksum_ = 0;
};

}  // namespace boomrt::loopbench
