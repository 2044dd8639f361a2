#pragma once
// The loop benchmark's tick: the ECU's whole cycle on the default 5-joint boom,
// the same EcuNode as boomrt-ecu, with real CAN frames over the in-process bus.
//   sensor node:   joint positions of a smooth trajectory -> 3 E2E-protected frames
//   operator node: a SetPoint at 10 Hz, a new target every 5 s (every 1.5 s with
//                  the setpoints and mixed workloads: mid-move, a replan) -> 4 frames
//   faults:        with the faults and mixed workloads the sensor withholds 25
//                  samples every 2 s (HOLD, re-acquisition, back to RUN)
//   tilt sensor:   with [sensors.tilt] present, SSI2 at 100 Hz (a 2 deg side slope)
//   ECU:           receive -> EcuNode (dispatch: decode, CRC, alive counter; one
//                  executive tick: estimator, fault machine, RNE wrench, truck step
//                  and stability, envelope, reference, control law; encode the
//                  joint commands and the rate-divided telemetry) -> send
//   monitor node:  receives and decodes the CG wrench (the round trip's far end)
// Decoded values are checked against what was sent; a mismatch or a missing sample
// makes the tick kDegraded and is counted (a withheld one is counted apart). Each
// tick's own compute time goes into a histogram of its path class (the EcuNode's
// TickPaths, tick_path.hpp). No heap after init().
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "boomrt/can/rx_dispatcher.hpp"
#include "boomrt/dynamics/boom.hpp"
#include "boomrt/ecu/ecu_node.hpp"
#include "boomrt/ecu/tick_path.hpp"
#include "boomrt/hal/in_process_bus.hpp"
#include "boomrt/machine_file/machine_config.hpp"
#include "boomrt/platform/duration_histogram.hpp"
#include "boomrt/platform/tick.hpp"
#include "loopbench_options.hpp"

namespace boomrt::loopbench {

struct SyntheticTickCounters {
  std::uint64_t ticks = 0;
  std::uint64_t samples_decoded = 0;      // ticks with a fresh joint-position sample at the ECU
  std::uint64_t samples_missing = 0;      // ticks without one, not withheld
  std::uint64_t samples_withheld = 0;     // samples the faults workload kept off the bus
  std::uint64_t position_mismatches = 0;  // decoded position off by more than the 1e-6 quantum
  std::uint64_t set_points_sent = 0;      // SetPoint samples from the operator node
  std::uint64_t wrenches_decoded = 0;     // complete CG wrench samples at the monitor (100 Hz)
  std::uint64_t wrench_mismatches = 0;    // decoded wrench off by more than half its quantum
  std::uint64_t send_failures = 0;
  std::uint64_t encode_failures = 0;
};

class SyntheticTick final : public platform::Tick {
 public:
  static constexpr int kJoints = 5;
  using Set = can::MessageSet<double, kJoints>;
  using Node = ecu::EcuNode<double, kJoints>;

  SyntheticTick() noexcept;

  // Builds the models, configures the ECU node from the machine file and attaches
  // the four bus nodes; false and error set on failure.
  bool init(const config::MachineConfig<kJoints>& cfg, double period_s, std::string& error,
            Workload workload = Workload::kSteady);

  platform::TickStatus tick(std::uint64_t now_us, std::uint64_t deadline_us) noexcept override;
  // Warm-up before the release (LoopConfig::prepare_lead_ns): a copy of the ECU
  // node receives the last sample again and runs this period's step on it, so the
  // real receive and step find their code, data and branch history warm; the node
  // itself is not touched.
  void prepare(std::uint64_t release_us) noexcept override;
  void on_overrun(std::uint32_t skipped_deadlines, std::uint64_t now_us) noexcept override;

  const SyntheticTickCounters& counters() const noexcept { return counters_; }
  // The compute time of the ticks of one path class (ecu::tick_path_class).
  const platform::DurationHistogram& compute_by_path(ecu::TickPathClass c) const noexcept {
    return compute_by_path_[static_cast<std::size_t>(c)];
  }
  const Node& node() const noexcept { return node_; }
  // A tip move on the ECU node, as an operator's TipSetPoint starts one (the next tick
  // starts it; the workload's next new SetPoint target supersedes it).
  void request_tip(ecu::TipMoveMode mode, const Vec3<double>& tip_truck_m, double move_time_s) noexcept {
    node_.request_tip(mode, tip_truck_m, move_time_s);
  }
  // The ECU's bus node (after a successful init()).
  const hal::InProcessNode& ecu_port() const noexcept { return *ecu_; }
  // Keeps the optimiser from discarding the dynamics: a sum over every output.
  double checksum() const noexcept { return checksum_; }

 private:
  void trajectory(double t_s, VecN<double, kJoints>& q) const noexcept;

  Model<double, kJoints> model_{};
  truck::TruckModel<double> truck_{};
  ecu::ExecutiveConfig<double, kJoints> config_{};
  Node node_{};
  Node::TxFrames tx_{};
  Node shadow_{};  // prepare()'s copy
  Node::TxFrames shadow_tx_{};
  can::JointPositions<double, kJoints> last_sent_{};  // the sensor's last sample
  std::array<double, kJoints> mid_{}, amplitude_{}, omega_{};
  double period_s_ = 1e-3;
  Workload workload_ = Workload::kSteady;
  std::array<platform::DurationHistogram, ecu::kTickPathClasses> compute_by_path_{};

  // The bus stamps frames with the loop's time, so the run is the same on a fake clock.
  class TickClock final : public hal::Clock {
   public:
    std::uint64_t now_us() const noexcept override { return now_us_; }
    std::uint64_t now_us_ = 0;
  };
  TickClock clock_{};
  bool node_configured_ = false;
  hal::InProcessBus bus_;
  can::CanAddressing addressing_{};
  // Constructed in place by init() with their filters (std::optional: no heap).
  std::optional<hal::InProcessNode> sensor_;
  std::optional<hal::InProcessNode> operator_;
  std::optional<hal::InProcessNode> ecu_;
  std::optional<hal::InProcessNode> monitor_;
  can::RxDispatcher<double, kJoints> monitor_rx_{};
  std::array<can::Frame, 16> rx_frames_{};
  can::CgWrench<double> wrench_sent_{};
  std::uint8_t position_counter_ = 0;
  std::uint8_t set_point_counter_ = 0;
  std::uint8_t set_point_sequence_ = 0;
  std::uint64_t next_set_point_us_ = 0;
  ecu::TiltSensorSetup tilt_{};
  std::uint64_t next_tilt_us_ = 0;
  std::uint64_t tick_index_ = 0;
  std::uint32_t pending_overruns_ = 0;
  SyntheticTickCounters counters_{};
  double checksum_ = 0;
};

}  // namespace boomrt::loopbench
