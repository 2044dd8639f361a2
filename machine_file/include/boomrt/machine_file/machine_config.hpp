#pragma once
// Loads a machine description (config/*.toml, each key commented there) into the
// core's parameter structs. Every value is checked; the first problem is reported as
// a ConfigError with file, line and key path. Unknown keys are errors too, so a typo
// never falls back to a default unnoticed.
#include <array>
#include <cstdint>
#include <limits>
#include <string>

#include "boomrt/control/reaction_times.hpp"
#include "boomrt/dynamics/model.hpp"
#include "boomrt/ecu/executive.hpp"
#include "boomrt/machine_file/config_error.hpp"
#include "boomrt/truck/params.hpp"
#include "boomrt/truck/stability.hpp"

namespace boomrt::config {

template <int N>
constexpr std::array<double, N> filled(double v) {
  std::array<double, N> a{};
  for (auto& x : a) x = v;
  return a;
}

// [control] and its optional sub-tables; every key but kp and kd is optional, with
// the defaults below (docs/control.md). Units: rad or m per joint type.
template <int N>
struct ControlSection {
  ecu::ControllerKind law = ecu::ControllerKind::kPdGravity;  // law = "pd" | "pd-gravity" | "computed-torque"
  std::array<double, N> kp{};
  std::array<double, N> kd{};
  std::array<double, N> effort_max = filled<N>(2.0e5);  // [N m] or [N]
  double ct_natural_frequency = 6.0;         // computed torque: error dynamics wn [rad/s], zeta = 1
  bool compensate_truck_lean = true;         // gravity compensation along slope + estimated lean
  // [control.estimator]
  std::array<double, N> estimator_bandwidth = filled<N>(20.0);  // [Hz]
  std::array<double, N> estimator_max_step = filled<N>(0.05);   // largest plausible innovation
  // [control.reference]; 0 = the joint type's default: 0.5 rad/s, 1 rad/s^2
  // (0.2 m/s, 0.4 m/s^2 prismatic)
  std::array<double, N> qd_max{};
  std::array<double, N> qdd_max{};
  // [control.envelope], centre-of-pressure margins [m] and the prediction horizon [s]
  double warning_margin = 0.30;
  double limit_margin = 0.10;
  double lookahead = 0.5;
  // [control.fault] and [control.estimator] lost_after / reacquire_after, in seconds:
  // ticks only once the executive is configured for its period.
  control::ReactionTimes reaction{};
  // [control.supervision]: a joint off its reference by more than tracking_error_max
  // [rad] or [m] for tracking_time [s], or an effort at its limit for saturation_time
  // [s], holds the boom and latches a FAULT hold_time [s] later. No bound: tracking is
  // not supervised.
  std::array<double, N> tracking_error_max = filled<N>(std::numeric_limits<double>::infinity());
  double tracking_time = 0.5;
  double saturation_time = 1.0;
  double supervision_hold_time = 0.2;
  // [control.payload]: the payload estimator and the rated-capacity check
  // (docs/control.md, "Payload belief"). effort_sigma 0 = the default sensor's:
  // 0.35 % of effort_max (0.25 % of a transducer whose full scale is 1.4 x effort_max).
  bool payload_estimate = false;  // absent: [boom.payload] believed (a boom without effort sensors)
  bool payload_hold_until_weighed = true;
  double payload_rated_kg = 0;           // 0: no rated capacity stated
  double payload_overload_factor = 1.2;
  std::array<double, N> payload_effort_sigma{};  // [N m] or [N], 1 sigma per sample
  double payload_memory = 2.0;           // [s] forgetting time constant
  double payload_min_data_time = 0.5;    // [s] of data (forgetting counted) before valid
  std::array<double, N> payload_rest_qd_max = filled<N>(0.05);   // [rad/s] or [m/s] motion gate
  std::array<double, N> payload_rest_qdd_max = filled<N>(0.2);   // [rad/s^2] or [m/s^2]
  bool payload_estimate_offset = false;  // also the offset along tool x, where observable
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
