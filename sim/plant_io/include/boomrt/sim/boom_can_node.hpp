#pragma once
// The boom hardware's side of the bus, as the ECU sees it: the sensor node sends
// JointPositions every period, JointEfforts at 100 Hz (when given measured
// efforts, sim::EffortSensors) and a BoomHeartbeat at 10 Hz, the actuator node takes
// E2E-valid JointCommands and falls back to kHold when they stop, and the ECU's
// telemetry is decoded for the simulator's logs. Faults from a FaultSchedule are
// applied to what is sent. The runner moves the frames (hal::CanBus, in-process or
// SocketCAN); this class never touches a bus. Fixed size, no heap.
//
// Per period:  node.receive(f, now) for each frame read from the bus;
//              tx = node.publish(now, sensors.measure(q_true),
//                                efforts.measure(plant.effort_applied)) -> bus;
//              node.flood_frames(now, tx) -> bus;  plant applies node.command(now).
// The boom's receive filter: hal::add_filters_for_sender<double, N>(list, a,
// can::Sender::kEcu). With it the kernel (or the in-process bus) drops flood frames
// before receive() sees them; receive() still counts them when no filter is set.
#include <array>
#include <cstddef>
#include <cstdint>

#include "boomrt/can/message_set.hpp"
#include "boomrt/can/message_slot.hpp"
#include "boomrt/can/message_tx.hpp"
#include "boomrt/can/rx_dispatcher.hpp"  // RxConfig: core's receive settings
#include "boomrt/dynamics/types.hpp"
#include "boomrt/sim/boom_node_counters.hpp"
#include "boomrt/sim/command_receiver.hpp"
#include "boomrt/sim/ecu_telemetry.hpp"
#include "boomrt/sim/fault_schedule.hpp"

namespace boomrt::sim {

constexpr std::uint64_t kBoomHeartbeatPeriod_us = 100000;  // 10 Hz
using can::kJointEffortsPeriod_us;                        // 100 Hz

template <int N>
class BoomCanNode {
 public:
  using Set = can::MessageSet<double, N>;
  static constexpr std::size_t kMaxTxFrames = 16;
  static constexpr unsigned kPositionFrames = Set::Positions::kSpec.frames;
  static constexpr unsigned kCommandFrames = Set::Commands::kSpec.frames;
  static constexpr unsigned kEffortFrames = Set::Efforts::kSpec.frames;
  static_assert(kPositionFrames + kEffortFrames + 1 <= kMaxTxFrames, "one period's frames fit TxFrames");

  struct TxFrames {
    std::array<can::Frame, kMaxTxFrames> frames{};
    std::size_t count = 0;
  };

  // Lifecycle, before the loop: addresses, how old a command may get before the
  // actuators hold (0: every command is already stale), the start of time. Resets
  // counters, sequences and telemetry; keeps the fault windows.
  void configure(const can::CanAddressing& a, std::uint64_t command_timeout_us,
                 std::uint64_t now_us);

  // Up to kMaxFaultWindows windows; false (and counted) when full or invalid
  // (check_fault_window names why).
  bool add_fault(const FaultWindow& w);
  void clear_faults() { faults_.clear(); }
  bool fault_active(FaultKind k, std::uint64_t now_us) const {
    return faults_.active(k, now_us) != nullptr;
  }
  const FaultSchedule& faults() const { return faults_; }

  // This period's frames from the boom, faults applied: JointPositions every call,
  // then a BoomHeartbeat when its 10 Hz absolute-time slot has come. tx is
  // overwritten. Also notes entries into command timeout for the counters.
  void publish(std::uint64_t now_us, const VecN<double, N>& q_measured, TxFrames& tx);

  // The same, plus JointEfforts (the measured efforts) when its 100 Hz absolute-time
  // slot has come, after the positions and before the heartbeat. A sensor-silence
  // fault silences it too; the other faults act on JointPositions only.
  void publish(std::uint64_t now_us, const VecN<double, N>& q_measured,
               const VecN<double, N>& effort_measured, TxFrames& tx);

  // kCommandFlood frames when a flood window is active (tx.count = 0 otherwise):
  // E2E-valid JointCommands, mode effort, from flood_source_address().
  void flood_frames(std::uint64_t now_us, TxFrames& tx);

  // One frame from the bus: JointCommands (E2E-checked, for the actuators) and the
  // ECU's telemetry; everything else is counted and dropped.
  void receive(const can::Frame& f, std::uint64_t now_us);

  // The actuators' command: the last complete, E2E-valid JointCommands, or mode kHold
  // with zero efforts when none arrived within command_timeout_us.
  ActuatorCommand<N> command(std::uint64_t now_us) const;
  bool command_timed_out(std::uint64_t now_us) const;

  const EcuTelemetry& telemetry() const { return telemetry_; }
  const BoomNodeCounters& counters() const { return counters_; }
  const CommandReceiver<N>& command_receiver() const { return commands_; }
  const can::CodecCounters& tx_codec_counters() const { return tx_codec_; }
  const can::CanAddressing& addressing() const { return addressing_; }

  // The source address of flood frames: by default the first of 0x90, 0x91, ...
  // that is no node's (ECU, boom, operator); set_flood_source_address refuses those.
  std::uint8_t flood_source_address() const { return flood_source_; }
  bool set_flood_source_address(std::uint8_t sa);

 private:
  void push(TxFrames& tx, const can::Frame& f) const {
    if (tx.count < kMaxTxFrames) tx.frames[tx.count++] = f;
  }
  void note_command_timeout(std::uint64_t now_us);
  void publish_impl(std::uint64_t now_us, const VecN<double, N>& q_measured,
                    const VecN<double, N>* effort_measured, TxFrames& tx);
  void publish_efforts(std::uint64_t now_us, const VecN<double, N>& effort_measured, TxFrames& tx);
  bool is_node_address(std::uint8_t sa) const {
    return sa == addressing_.ecu_source_address || sa == addressing_.boom_sensor_source_address ||
           sa == addressing_.operator_source_address;
  }
  template <class Slot, class V>
  void receive_telemetry(Slot& slot, Received<V>& into, const can::Frame& f, std::uint64_t now_us);

  can::CanAddressing addressing_{};
  std::uint64_t command_timeout_us_ = 0;
  std::uint64_t start_us_ = 0;
  FaultSchedule faults_{};
  BoomNodeCounters counters_{};
  can::CodecCounters tx_codec_{};

  // JointPositions sequence: the counter of the next sample, and of the last one sent.
  std::uint8_t next_counter_ = 0;
  std::uint8_t last_counter_ = 0;
  bool sent_any_ = false;
  can::MessageTx<typename Set::BoomHeartbeat> heartbeat_tx_{};
  std::uint64_t next_heartbeat_us_ = 0;
  can::MessageTx<typename Set::Efforts> efforts_tx_{};
  std::uint64_t next_efforts_us_ = 0;

  std::uint8_t flood_source_ = 0x90;
  std::uint8_t flood_counter_ = 0;
  unsigned flood_next_frame_ = 0;

  CommandReceiver<N> commands_{};
  bool in_command_timeout_ = false;
  can::MessageSlot<typename Set::EcuHeartbeat> ecu_heartbeat_{};
  can::MessageSlot<typename Set::Status> status_{};
  can::MessageSlot<typename Set::Wheels> wheels_{};
  can::MessageSlot<typename Set::Wrench> wrench_{};
  can::MessageSlot<typename Set::Stability> stability_{};
  can::MessageSlot<typename Set::Envelope> envelope_{};
  can::MessageSlot<typename Set::Payload> payload_{};
  can::MessageSlot<typename Set::TipStatus> tip_status_{};
  can::CodecCounters rx_codec_{};
  EcuTelemetry telemetry_{};
};

}  // namespace boomrt::sim

#include "boomrt/sim/boom_can_node_impl.hpp"

namespace boomrt::sim {
extern template class BoomCanNode<4>;
extern template class BoomCanNode<5>;
}  // namespace boomrt::sim
