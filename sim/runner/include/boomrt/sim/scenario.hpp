#pragma once
// A simulation scenario: where the boom starts, what the operator asks for and when,
// the payload and the ground, and which faults to inject. Built in by name
// (builtin_scenario) or read from a TOML file (load_scenario_file). Joint vectors
// hold one entry per joint of the machine the scenario runs on.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "boomrt/dynamics/model.hpp"
#include "boomrt/machine_file/config_error.hpp"

namespace boomrt::cli {

// What a set point asks for: joint positions (a SetPoint frame), a bucket-tip target
// with the stability-optimal or the nearest shape, or a rebalance (TipSetPoint frames).
enum class SetPointKind : std::uint8_t { kJoints, kTipStable, kTipNearest, kRebalance };

const char* to_string(SetPointKind k);  // "joints", "stable", "nearest", "rebalance"

struct ScenarioSetPoint {
  double time_s = 0;        // when the operator sends it
  std::vector<double> q;    // kJoints: target [rad] or [m] per joint
  double move_time_s = 0;   // requested move duration; 0 = as fast as the reference limits allow
  SetPointKind kind = SetPointKind::kJoints;
  std::array<double, 3> tip_m{};  // kTipStable, kTipNearest: the tip's target [m, truck axes]

  bool is_tip() const { return kind != SetPointKind::kJoints; }  // sent as a TipSetPoint
};

// The TipSetPoint's ranges (can/tip_set_point.hpp): tip coordinates and move time.
constexpr double kMaxTipCoordinate_m = 83.88607;
constexpr double kMaxTipMoveTime_s = 65.535;

struct ScenarioFault {
  std::string kind;         // a fault name accepted by sim::parse_fault_kind ("sensor-silence", ...)
  double start_s = 0;
  double end_s = 0;
  int joint = 0;            // for angle-jump
  double magnitude = 0;     // angle jump [rad or m], counter jump [counts], flood [frames per period]
};

// The simulated sensors, where a scenario states them ([sensors]); each absent
// field keeps the simulator's default sensor (docs/sim.md, "Sensors").
struct ScenarioSensors {
  std::optional<std::vector<double>> effort_noise;     // 1 sigma per joint [N m or N]
  std::optional<std::vector<double>> effort_bias;      // per joint [N m or N]
  std::optional<std::vector<double>> effort_quantum;   // converter step per joint [N m or N]; 0 = none
  std::optional<std::vector<double>> position_noise;   // 1 sigma per joint [rad or m]
  std::optional<std::vector<double>> position_quantum; // encoder step per joint [rad or m]; 0 = none
  std::optional<double> position_latency_s;            // [s] sample delay, whole control periods
  std::optional<std::uint64_t> seed;                   // the noise sequences (effort: seed, position: seed + 1)
};

struct Scenario {
  std::string name;
  std::string description;
  double duration_s = 8;
  std::optional<std::string> controller;   // pd | pd-gravity | computed-torque; default: pd-gravity
  std::vector<double> start_q;
  std::vector<ScenarioSetPoint> set_points;
  // Truth, the plant's only: the ECU knows the machine file's [boom.payload] and
  // measures the rest (efforts, tilt sensor).
  std::optional<double> payload_kg;        // the payload's true mass (default: the machine file's)
  std::optional<std::array<double, 3>> payload_offset_m;  // where it truly sits [m, tool frame]
  double slope_roll_rad = 0;               // the ground's slope (ISO 8855)
  double slope_pitch_rad = 0;
  std::vector<ScenarioFault> faults;
  ScenarioSensors sensors;
};

// Names of the built-in scenarios, for --help and error messages.
const std::vector<std::string>& builtin_scenario_names();

// The built-in scenario `name` for `boom` (its joint count, types and limits).
// The paper's poses list the revolute joints (turntable, lower boom, upper boom,
// bucket); a prismatic joint of the machine is inserted retracted (at its lower limit).
template <int N>
bool builtin_scenario(const std::string& name, const Model<double, N>& boom, Scenario& out, std::string& error);

// A scenario file for a machine of `joints` joints; errors name FILE:LINE: key.
bool load_scenario_file(const std::string& path, int joints, Scenario& out, config::ConfigError& err);

// Checks that every pose is inside the joint limits and times are ordered; the
// message names the scenario, the field and the joint.
template <int N>
bool check_scenario(const Scenario& s, const Model<double, N>& boom, std::string& error);

}  // namespace boomrt::cli
