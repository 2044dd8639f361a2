#pragma once
// Loads a machine description (config/*.toml, each key commented there) into the
// core's parameter structs. Every value is checked; the first problem is reported as
// a ConfigError with file, line and key path. Unknown keys are errors too, so a typo
// never falls back to a default unnoticed.
#include <array>
#include <cstdint>
#include <string>

#include "boomrt/control/payload_times.hpp"
#include "boomrt/control/reaction_times.hpp"
#include "boomrt/dynamics/model.hpp"
#include "boomrt/ecu/executive.hpp"
#include "boomrt/machine_file/config_error.hpp"
#include "boomrt/truck/params.hpp"
#include "boomrt/truck/stability.hpp"

namespace boomrt::config {

// [control] and its optional sub-tables, read into the core's own configuration so
// every default is the core's (docs/control.md); only kp and kd are required. What the
// file states in other units than the executive keeps (seconds for tick counts and the
// estimator's memory, a natural frequency for the computed-torque gains, a sigma that
// defaults from effort_max) waits here for the loop's period: executive_config_from.
// Units: rad or m per joint type.
template <int N>
struct ControlSection {
  // law, effort_max, compensate_truck_lean, [control.estimator] bandwidth / max_step,
  // [control.reference] (the joint type's rates where none stated), [control.envelope]
  // with lookahead, [control.supervision] bounds and times, [control.payload] switches,
  // capacity and motion gate. Joint limits, gains and the period are set from the
  // model, kp / kd and the loop by executive_config_from.
  ecu::ExecutiveConfig<double, N> executive{};
  std::array<double, N> kp{};
  std::array<double, N> kd{};
  double ct_natural_frequency = control::kDefaultComputedTorqueWn;  // error dynamics wn [rad/s], zeta = 1
  // [control.fault], [control.estimator] lost_after / reacquire_after and
  // [control.supervision] hold_time, in seconds.
  control::ReactionTimes reaction{};
  control::PayloadTimes payload_times{};  // [control.payload] memory, min_data_time [s]
  // [control.payload] effort_sigma [N m] or [N], 1 sigma per sample; 0 = the default
  // sensor's: 0.35 % of effort_max (0.25 % of a transducer whose full scale is 1.4 x effort_max).
  std::array<double, N> payload_effort_sigma{};
};

// [sensors.tilt]: the chassis tilt sensor (J1939 SSI2, docs/can.md). Every key is
// optional; without the table the truck has the sensor with these defaults.
struct TiltSensorSection {
  bool present = true;              // false: level ground assumed (unsafe on a slope)
  std::uint8_t source_address = 0xE2;
  double timeout_s = 0.05;          // no accepted SSI2 frame this long: attitude invalid
  double max_angle_rad = 0.5235987755982988;   // 30 deg: |roll|, |pitch| beyond: implausible
  double max_rate_radps = 0.3490658503988659;  // 20 deg/s: faster change: implausible
  double hold_after_s = 0.03;       // attitude invalid this long in RUN -> HOLD
};

template <int N>
struct MachineConfig {
  std::string path;
  ModelParams<double, N> boom{};
  std::array<std::string, N> joint_names{};
  truck::TruckParams<double> truck{};            // [truck], [truck.front], [truck.rear]
  truck::StabilityThresholds<double> stability{};  // [truck.stability] (optional)
  ControlSection<N> control{};
  TiltSensorSection tilt{};                      // [sensors.tilt] (optional)
};

// Number of [[boom.joints]] tables in the file (to choose the compiled N).
// Returns false and fills err when the file cannot be read or has no joints.
bool read_joint_count(const std::string& path, int& count, ConfigError& err);

// Loads and validates the whole file for a boom of exactly N joints.
template <int N>
bool load_machine(const std::string& path, MachineConfig<N>& out, ConfigError& err);

// Builds the core model from a loaded config (already validated by load_machine).
template <int N>
bool build_model_from(const MachineConfig<N>& cfg, Model<double, N>& model, ConfigError& err);

}  // namespace boomrt::config
