#pragma once
// One closed-loop simulation run: the plant (boom + truck physics), the boom's
// hardware on the bus (encoders, CAN node, injected faults), the operator (set
// points over CAN) and -- in lockstep mode -- the ECU itself (the same EcuNode that
// boomrt-ecu runs), all on one bus. Nothing but CAN frames passes between the
// plant side and the ECU.
//
// Each control period k (t = k dt):
//   1. the boom node takes the frames that arrived (commands, telemetry);
//   2. the actuators' command for [t, t+dt] is the node's (kHold when stale); the
//      row for t is logged; the plant advances to t+dt;
//   3. the encoders measure the new state; the boom node publishes it; the chassis
//      tilt sensor sends SSI2 (100 Hz) from the true attitude (slope + lean); the
//      operator sends its set point (10 Hz, and at once when it changes);
//   4. lockstep: the ECU reads its frames, ticks at t+dt and sends its commands
//      (with EcuTiming, at its own release times between the plant's periods).
//      Real time (--can): boomrt-ecu, another process, does that on its own clock;
//      this loop sleeps to the next absolute deadline.
#include <time.h>

#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "boomrt/can/message_set.hpp"
#include "boomrt/ecu/ecu_node.hpp"
#include "boomrt/hal/in_process_bus.hpp"
#include "boomrt/hal/message_filters.hpp"
#include "boomrt/hal/monotonic_clock.hpp"
#include "boomrt/hal/simulated_clock.hpp"
#include "boomrt/hal/socketcan_bus.hpp"
#include "boomrt/machine_file/executive_config.hpp"
#include "boomrt/sim/candump_log.hpp"
#include "boomrt/sim/boom_can_node.hpp"
#include "boomrt/sim/boom_truck_plant.hpp"
#include "boomrt/sim/joint_sensors.hpp"
#include "boomrt/sim/machine_loader.hpp"
#include "boomrt/sim/run_log.hpp"
#include "boomrt/sim/scenario.hpp"
#include "boomrt/sim/settling.hpp"
#include "boomrt/sim/tilt_sensor_node.hpp"

namespace boomrt::cli {

// Lockstep with the ECU as a loop of its own (the conditions of a plant and an ECU
// that free-run at one rate as two programs): each ECU release comes phase_us after
// the plant's period starts, wakes up a seeded uniform [0, jitter_us] later, and is
// skipped with probability skip_rate (an overrun: the next tick reports it). A tick
// that wakes after the plant's next period has begun reads two samples and the next
// none, as in the HIL guest.
struct EcuTiming {
  double phase_us = 0;
  double jitter_us = 0;
  double skip_rate = 0;
  std::uint64_t seed = 1;
  double frame_gap_us = 0;  // the boom node's frames leave this far apart (0: at once)
};

struct SimOptions {
  std::string out_dir;
  std::string can_interface;       // empty: lockstep over the in-process bus
  ecu::ControllerKind controller = ecu::ControllerKind::kPdGravity;
  double rate_hz = 1000;
  double duration_s = 0;           // 0: the scenario's
  bool plots = true;
  bool dormand_prince = false;     // the adaptive accuracy integrator instead of fixed steps
  bool progress = true;
  std::optional<EcuTiming> ecu_timing;  // empty: the ECU ticks with the plant's period
  std::string candump_path;        // non-empty: capture the bus there (candump -L format)
};

// How the ECU reacted to one injected fault, as the plant side saw it on the bus.
struct FaultReaction {
  std::string kind;
  double start_s = 0, end_s = 0;
  std::optional<double> detected_after_ms;  // first ECU state other than running after the start
  std::string reaction = "none";            // the states it went through, e.g. "hold->fault"
  std::string last_state;
  std::optional<double> recovered_at_s;     // back to running after the fault ended
  std::uint64_t driven_while_not_running = 0;  // periods in effort mode in which a joint sped up
                                                // while the ECU reported it was not running
};

const char* controller_mode_name(can::ControllerMode m);

template <int N>
class SimRun {
 public:
  using Set = can::MessageSet<double, N>;
  using Vec = VecN<double, N>;

  SimRun(const LoadedMachine<N>& machine, const truck::TruckModel<double>& truck, const Scenario& scenario,
         const SimOptions& options)
      : m_(machine), truck_(truck), s_(scenario), o_(options), meter_(machine.model) {}

  // The plant's boom: the machine's with the scenario's true payload.
  static Model<double, N> true_boom(const Model<double, N>& machine, const Scenario& s);

  // Everything before the loop; false with `error` (configuration, CAN interface).
  bool prepare(std::string& error);
  // Runs to the end or until *stop turns true; writes CSV, summary and plots.
  // Returns 0, or 1 when an output could not be written.
  int run(const std::atomic<bool>* stop);
  // A few lines for people: settling, overshoot, error, stability, faults, where the files are.
  void print_digest(std::FILE* out) const;
  // summary.json's text as run() wrote it (empty before).
  const std::string& summary_json() const { return summary_json_; }

 private:
  void drain_boom(std::uint64_t now_us);
  void publish(std::uint64_t now_us);
  void publish_tilt(std::uint64_t now_us);
  sim::ChassisAttitude true_attitude() const;
  void operator_step(std::uint64_t now_us);
  void ecu_step(std::uint64_t now_us);
  void ecu_ticks_before(std::uint64_t now_us);
  void send_deferred_until(std::uint64_t t_us);
  void schedule_ecu_tick();
  void follow_path(const Vec& q, bool running);
  void send_all(hal::CanBus& bus, const can::Frame* frames, std::size_t n);
  void setup_log();
  void log_row(double t_s, const sim::ActuatorCommand<N>& cmd);
  void observe(double t_s, const sim::ActuatorCommand<N>& cmd);
  bool write_summary(bool interrupted, double wall_s, const std::string& plot_error, std::string& error);
  std::string unsettled_reason() const;

  const LoadedMachine<N>& m_;
  const truck::TruckModel<double>& truck_;
  const Scenario& s_;
  SimOptions o_;
  std::uint64_t period_us_ = 1000;
  double dt_s_ = 0.001;
  double duration_s_ = 0;
  std::string summary_json_;

  Model<double, N> plant_model_{};  // the truth (scenario payload); the ECU gets m_.model
  sim::BoomTruckPlant<N> plant_{};
  sim::JointSensors<N> sensors_{};
  sim::EffortSensors<N> effort_sensors_{};
  sim::BoomCanNode<N> boom_{};
  sim::TiltSensorNode tilt_sensor_{};  // the chassis tilt sensor, its own node on the bus
  ecu::TiltSensorSetup tilt_setup_{};  // [sensors.tilt]: present, source address, checks
  can::CanAddressing addressing_{};

  hal::SimulatedClock sim_clock_{0};
  hal::MonotonicClock mono_clock_{};
  std::unique_ptr<hal::InProcessBus> bus_;
  CandumpLog candump_;
  bool capturing_ = false;
  std::unique_ptr<hal::InProcessNode> boom_port_, operator_port_, ecu_port_;
  std::unique_ptr<hal::SocketCanBus> socket_;
  hal::CanBus* boom_bus_ = nullptr;
  hal::CanBus* operator_bus_ = nullptr;
  std::uint64_t t0_us_ = 0;  // bus time of t = 0

  std::unique_ptr<ecu::EcuNode<double, N>> ecu_;
  std::uint32_t stalled_ticks_ = 0;
  std::mt19937_64 ecu_rng_{1};
  std::uint64_t ecu_release_ = 0;     // index of the ECU's next release (two loops)
  std::uint64_t next_ecu_tick_us_ = 0;
  std::uint64_t ecu_skipped_releases_ = 0;
  struct DeferredFrame {
    std::uint64_t at_us = 0;
    can::Frame frame{};
  };
  std::array<DeferredFrame, 64> deferred_{};  // the boom node's frames still on their way
  std::size_t deferred_count_ = 0;
  // The operator's path: from where the boom was when the set point went out to the
  // set point. Its box is where the boom may be while the ECU runs.
  Vec path_from_ = Vec::Zero();
  Vec path_to_ = Vec::Zero();
  bool have_path_ = false;
  double max_path_deviation_ = 0;     // [rad or m] outside the box while running

  std::size_t next_set_point_ = 0;
  std::size_t pending_set_point_ = 0;
  bool have_pending_ = false;
  std::uint8_t set_point_counter_ = 0;
  std::uint64_t last_set_point_us_ = 0;
  bool sending_set_point_ = false;
  can::SetPoint<double, N> set_point_{};

  SettlingMeter<N> meter_;
  RunLog log_{};
  struct Columns {
    int t = 0, q = 0, qd = 0, q_ref = 0, q_est = 0, qd_est = 0, effort_cmd = 0, effort = 0, mount = 0, cg = 0, loads = 0, lifted = 0;
    int min_load_ratio = 0, cop_margin = 0, force_angle = 0, tip_over = 0, mode = 0, ecu_mode = 0, fault_code = 0;
    int envelope_scale = 0, envelope_reason = 0, ecu_margin = 0, ecu_margin_predicted = 0;
    int applied_force_angle = 0, applied_tip_over = 0;
    int payload_true = 0, payload_estimate = 0, payload_believed = 0;
    int attitude_true = 0, attitude_est = 0;  // roll, pitch each
  } col_{};
  std::vector<FaultReaction> reactions_;
  double min_cop_margin_m_ = 1e300;
  double min_load_ratio_ = 1e300;
  bool any_lifted_ = false;
  bool tipped_ = false;
  double min_force_angle_Nrad_ = 1e300;
  double min_applied_force_angle_Nrad_ = 1e300;
  std::uint64_t applied_tip_over_periods_ = 0;
  std::uint64_t periods_ = 0;
  std::uint64_t effort_periods_ = 0;
  Vec last_qd_ = Vec::Zero();
  std::uint64_t set_points_sent_ = 0;
  // The ECU's payload estimate as PayloadEstimate reported it (time, mass), for the
  // worst error over the run's last second.
  std::vector<std::pair<double, double>> payload_estimates_;
};

}  // namespace boomrt::cli

#include "boomrt/sim/sim_run_impl.hpp"
