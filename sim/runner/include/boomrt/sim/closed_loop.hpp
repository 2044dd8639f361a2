#pragma once
// The closed loop of one simulation run: the plant (boom + truck physics), the boom's
// hardware on the bus (encoders, CAN node, injected faults), the chassis tilt sensor,
// the operator (set points over CAN) and -- in lockstep mode -- the ECU itself (the
// same EcuNode that boomrt-ecu runs), all on one bus. Nothing but CAN frames passes
// between the plant side and the ECU. What is recorded and summed up of the run is
// the PeriodObserver's business (SimRun's recorder and statistics).
//
// Each control period k (t = k dt):
//   1. the encoders' last measurement goes out from the boom node; the chassis tilt
//      sensor sends SSI2 (100 Hz) from the true attitude (slope + lean); the operator
//      sends its set point (10 Hz, and at once when it changes);
//   2. lockstep: the ECU reads its frames, ticks at t and sends its commands (with
//      EcuTiming, at its own release times between the plant's periods). Real time
//      (--can): boomrt-ecu, another process, does that on its own clock; this loop
//      sleeps to the next absolute deadline;
//   3. the boom node takes the frames that arrived (commands, telemetry); the
//      actuators' command for [t, t+dt] is the node's (kHold when stale); the
//      observer sees the state at t; the plant advances to t+dt.
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "boomrt/can/message_set.hpp"
#include "boomrt/ecu/ecu_node.hpp"
#include "boomrt/hal/bus_monitor.hpp"
#include "boomrt/hal/in_process_bus.hpp"
#include "boomrt/hal/monotonic_clock.hpp"
#include "boomrt/hal/simulated_clock.hpp"
#include "boomrt/hal/socketcan_bus.hpp"
#include "boomrt/sim/boom_can_node.hpp"
#include "boomrt/sim/boom_truck_plant.hpp"
#include "boomrt/sim/ecu_release_schedule.hpp"
#include "boomrt/sim/joint_sensors.hpp"
#include "boomrt/sim/machine_loader.hpp"
#include "boomrt/sim/operator_console.hpp"
#include "boomrt/sim/scenario.hpp"
#include "boomrt/sim/sim_options.hpp"
#include "boomrt/sim/tilt_sensor_node.hpp"

namespace boomrt::cli {

// The plant's boom: the machine's with the scenario's true payload.
template <int N>
Model<double, N> true_boom(const Model<double, N>& machine, const Scenario& s);

// Who watches the loop, told in the period's order.
template <int N>
class PeriodObserver {
 public:
  virtual ~PeriodObserver() = default;
  // The operator's set point `target` went out for the first time at t_s.
  virtual void on_set_point(double t_s, const VecN<double, N>& target) = 0;
  // The scenario's tip or rebalance entry `index` went out for the first time at t_s,
  // as the TipSetPoint of `sequence`.
  virtual void on_tip_request(double t_s, std::size_t index, std::uint8_t sequence) = 0;
  // The state at t_s and the actuators' command for [t_s, t_s + dt], before the plant advances.
  virtual void on_period(double t_s, const sim::ActuatorCommand<N>& cmd) = 0;
};

struct LoopOutcome {
  bool interrupted = false;  // *stop turned true before the end
  double wall_s = 0;         // wall-clock time the loop took
};

template <int N>
class ClosedLoop {
 public:
  using Vec = VecN<double, N>;

  // All four outlive the loop.
  ClosedLoop(const LoadedMachine<N>& machine, const truck::TruckModel<double>& truck, const Scenario& scenario,
             const SimOptions& options)
      : m_(machine), truck_(truck), s_(scenario), o_(options) {}

  // Everything before the loop; false with `error` (configuration, CAN interface).
  bool prepare(std::string& error);
  // Every frame on the wire goes to `capture` as well (nullptr: none). In lockstep the
  // bus shows it every frame; over SocketCAN, what this process sends and receives.
  void set_capture(hal::BusMonitor* capture);
  // Runs the periods to the end of the run, or until *stop turns true.
  LoopOutcome run(const std::atomic<bool>* stop, PeriodObserver<N>& observer);

  const LoadedMachine<N>& machine() const { return m_; }
  const truck::TruckModel<double>& truck() const { return truck_; }
  const Scenario& scenario() const { return s_; }
  const SimOptions& options() const { return o_; }
  const Model<double, N>& plant_model() const { return plant_model_; }  // the truth
  const sim::PlantSample<N>& sample() const { return plant_.sample(); }
  sim::ChassisAttitude true_attitude() const;
  const sim::SensorConfig<N>& position_sensors() const { return sensors_.config(); }
  const sim::EffortSensorConfig<N>& effort_sensors() const { return effort_sensors_.config(); }
  const sim::TiltSensorNode& tilt_sensor() const { return tilt_sensor_; }
  const ecu::TiltSensorSetup& tilt_setup() const { return tilt_setup_; }
  // The ECU's telemetry as the boom node received it, and the node's counters.
  const sim::EcuTelemetry& telemetry() const { return boom_.telemetry(); }
  const sim::BoomNodeCounters& boom_counters() const { return boom_.counters(); }
  // The lockstep ECU; nullptr over SocketCAN.
  const ecu::EcuNode<double, N>* ecu() const { return ecu_.get(); }
  bool over_socketcan() const { return socket_ != nullptr; }
  std::uint64_t t0_us() const { return t0_us_; }  // bus time of t = 0
  double dt_s() const { return dt_s_; }
  double duration_s() const { return duration_s_; }
  std::uint64_t periods_run() const { return periods_; }
  std::uint64_t skipped_releases() const { return schedule_.skipped_releases(); }
  std::uint64_t set_points_sent() const { return operator_.set_points_sent(); }
  std::uint64_t tip_set_points_sent() const { return operator_.tip_set_points_sent(); }
  // The bucket tip the plant's joints put it at: forward kinematics, truck axes
  // (mount_position_m + R_mount p0, as the tip moves and StableTipShape compute it).
  Vec3<double> reached_tip_m() const;

 private:
  bool prepare_sensors(std::string& error);
  bool prepare_faults(std::string& error);
  bool prepare_ecu(std::string& error);
  void drain_boom(std::uint64_t now_us);
  void publish(std::uint64_t now_us);
  void publish_tilt(std::uint64_t now_us);
  void operator_step(std::uint64_t now_us, PeriodObserver<N>& observer);
  void ecu_step(std::uint64_t now_us);
  void ecu_ticks_before(std::uint64_t now_us);
  void send_deferred_until(std::uint64_t t_us);
  void send_all(hal::CanBus& bus, const can::Frame* frames, std::size_t n);

  const LoadedMachine<N>& m_;
  const truck::TruckModel<double>& truck_;
  const Scenario& s_;
  const SimOptions& o_;
  std::uint64_t period_us_ = 1000;
  double dt_s_ = 0.001;
  double duration_s_ = 0;
  std::uint64_t periods_ = 0;

  Model<double, N> plant_model_{};  // the truth (scenario payload); the ECU gets m_.model
  mutable Data<double, N> tip_data_{};  // reached_tip_m's kinematics
  sim::BoomTruckPlant<N> plant_{};
  sim::JointSensors<N> sensors_{};
  sim::EffortSensors<N> effort_sensors_{};
  sim::BoomCanNode<N> boom_{};
  sim::TiltSensorNode tilt_sensor_{};  // the chassis tilt sensor, its own node on the bus
  ecu::TiltSensorSetup tilt_setup_{};  // [sensors.tilt]: present, source address, checks
  can::CanAddressing addressing_{};
  OperatorConsole<N> operator_{};

  hal::SimulatedClock sim_clock_{0};
  hal::MonotonicClock mono_clock_{};
  std::unique_ptr<hal::InProcessBus> bus_;
  hal::BusMonitor* capture_ = nullptr;
  std::unique_ptr<hal::InProcessNode> boom_port_, operator_port_, ecu_port_;
  std::unique_ptr<hal::SocketCanBus> socket_;
  hal::CanBus* boom_bus_ = nullptr;
  hal::CanBus* operator_bus_ = nullptr;
  std::uint64_t t0_us_ = 0;

  std::unique_ptr<ecu::EcuNode<double, N>> ecu_;
  std::uint32_t stalled_ticks_ = 0;
  EcuReleaseSchedule schedule_{};
  struct DeferredFrame {
    std::uint64_t at_us = 0;
    can::Frame frame{};
  };
  std::array<DeferredFrame, 64> deferred_{};  // the boom node's frames still on their way
  std::size_t deferred_count_ = 0;
};

extern template Model<double, 4> true_boom<4>(const Model<double, 4>&, const Scenario&);
extern template Model<double, 5> true_boom<5>(const Model<double, 5>&, const Scenario&);
extern template class ClosedLoop<4>;
extern template class ClosedLoop<5>;

}  // namespace boomrt::cli
