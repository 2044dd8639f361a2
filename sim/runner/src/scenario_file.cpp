// Scenario files (TOML):
//
//   name = "lift-and-slew"          # optional (default: the file's name)
//   description = "..."             # optional
//   duration = 10.0                 # [s]
//   controller = "pd-gravity"       # optional: pd | pd-gravity | computed-torque
//   start = [0.0, 0.26, 0.0, 0.0, 0.0]
//   payload = 159.0                 # optional [kg]: the plant's true payload (default:
//                                   # the machine file's); the ECU is not told it
//   payload_offset = [0.0, 0.0, 0.0]  # optional [m, tool frame]: where it truly sits
//   slope_roll = 0.0                # optional [rad], the ground's slope (ISO 8855): the
//   slope_pitch = 0.0               # plant's only; the ECU measures it (tilt sensor)
//   [[setpoint]]                    # the operator's set points, in time order
//   time = 0.5                      # [s] when it is sent
//   q = [1.0, 0.26, 0.0, 0.0, 0.0]   # one of: q (joints),
//                                   # tip = [x, y, z] ([m], truck axes, with an optional
//                                   # mode = "stable" | "nearest"), rebalance = true
//   move_time = 0.0                 # optional [s]; 0 = as fast as the limits allow
//   [[fault]]                       # optional faults to inject
//   kind = "sensor-silence"         # see `boomrt sim --help`
//   start = 2.0                     # [s]
//   end = 2.5                       # [s]
//   joint = 1                       # optional, 1-based (angle-jump)
//   magnitude = 0.0                 # optional (angle-jump [rad|m], counter-jump [counts], flood [frames])
#include <array>
#include <cmath>
#include <string_view>

#include "boomrt/machine_file/toml_reader.hpp"
#include "boomrt/sim/fault_window.hpp"
#include "boomrt/sim/scenario.hpp"

namespace boomrt::cli {
namespace {

using config::TomlReader;

// The scenario file words its type errors "must be a number" where the machine file
// says "expected a number, got a string"; scripts match both, so each keeps its own.

// A finite number (integer or float). `required` false leaves `out` as it is when absent.
bool number(TomlReader& r, const toml::table& t, const std::string& path, std::string_view key, bool required,
            double& out) {
  const toml::node* n = nullptr;
  if (!r.member(t, config::toml_line(t), path, key, required, n)) return false;
  if (n == nullptr) return true;
  switch (config::to_number(*n, out)) {
    case config::NumberStatus::kOk: return true;
    case config::NumberStatus::kNotFinite: return r.fail(n, config::key_path(path, key), "must be a finite number");
    case config::NumberStatus::kNotANumber: break;
  }
  return r.fail(n, config::key_path(path, key), "must be a number");
}

bool text(TomlReader& r, const toml::table& t, const std::string& path, std::string_view key, bool required,
          std::string& out) {
  const toml::node* n = nullptr;
  if (!r.member(t, config::toml_line(t), path, key, required, n)) return false;
  if (n == nullptr) return true;
  if (!n->is_string()) return r.fail(n, config::key_path(path, key), "must be a string");
  out = n->as_string()->get();
  return true;
}

// One finite number per joint.
bool joint_vector(TomlReader& r, const toml::table& t, const std::string& path, std::string_view key, int joints,
                  std::vector<double>& out) {
  const toml::node* n = nullptr;
  if (!r.member(t, config::toml_line(t), path, key, true, n)) return false;
  const std::string at = config::key_path(path, key);
  const toml::array* a = n->as_array();
  if (a == nullptr) return r.fail(n, at, "must be an array of " + std::to_string(joints) + " numbers");
  if (a->size() != static_cast<std::size_t>(joints)) {
    return r.fail(n, at,
                  "has " + std::to_string(a->size()) + " entries; the machine has " + std::to_string(joints) +
                      " joints");
  }
  out.assign(a->size(), 0.0);
  for (std::size_t i = 0; i < a->size(); ++i) {
    if (config::to_number((*a)[i], out[i]) != config::NumberStatus::kOk) {
      return r.fail(&(*a)[i], at + "[" + std::to_string(i) + "]", "must be a finite number");
    }
  }
  return true;
}

// [sensors]: per-joint vectors of non-negative numbers (bias: any finite number),
// each optional.
bool read_sensors(TomlReader& r, const toml::table& root, int joints, ScenarioSensors& out) {
  const toml::node* n = root.get("sensors");
  if (n == nullptr) return true;
  const toml::table* t = n->as_table();
  if (t == nullptr) return r.fail(n, "sensors", "must be a table ([sensors])");
  if (!r.only_keys(*t, "sensors", {"effort_noise", "effort_bias", "effort_quantum", "position_noise",
                                   "position_quantum", "position_latency", "seed"})) {
    return false;
  }
  const struct {
    const char* key;
    std::optional<std::vector<double>>* field;
    bool signed_ok;
  } vectors[] = {{"effort_noise", &out.effort_noise, false},   {"effort_bias", &out.effort_bias, true},
                 {"effort_quantum", &out.effort_quantum, false}, {"position_noise", &out.position_noise, false},
                 {"position_quantum", &out.position_quantum, false}};
  for (const auto& v : vectors) {
    if (t->get(v.key) == nullptr) continue;
    std::vector<double> values;
    if (!joint_vector(r, *t, "sensors", v.key, joints, values)) return false;
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (!v.signed_ok && values[i] < 0) {
        return r.fail(&(*t->get(v.key)->as_array())[i], "sensors." + std::string(v.key) + "[" + std::to_string(i) + "]",
                      "must not be negative");
      }
    }
    *v.field = values;
  }
  if (t->get("position_latency") != nullptr) {
    double latency = 0;
    if (!number(r, *t, "sensors", "position_latency", true, latency)) return false;
    if (!(latency >= 0) || latency > 0.064) {
      return r.fail(t->get("position_latency"), "sensors.position_latency", "must be in [0, 0.064] s");
    }
    out.position_latency_s = latency;
  }
  if (const toml::node* seed = t->get("seed")) {
    const auto* v = seed->as_integer();
    if (v == nullptr || v->get() < 0) return r.fail(seed, "sensors.seed", "must be a non-negative integer");
    out.seed = static_cast<std::uint64_t>(v->get());
  }
  return true;
}

// What a [[setpoint]] asks for: exactly one of q (joints), tip (with an optional mode)
// and rebalance = true.
bool set_point_target(TomlReader& r, const toml::table& t, const std::string& path, int joints,
                      ScenarioSetPoint& p) {
  const int given = (t.get("q") != nullptr) + (t.get("tip") != nullptr) + (t.get("rebalance") != nullptr);
  if (given == 0) {
    return r.fail(config::toml_line(t), config::key_path(path, "q"),
                  "missing key (a set point has one of q, tip and rebalance = true)");
  }
  if (given > 1) {
    const char* key = t.get("q") != nullptr && t.get("tip") != nullptr ? "tip" : "rebalance";
    return r.fail(t.get(key), config::key_path(path, key), "give one of q, tip and rebalance = true, not several");
  }
  if (t.get("mode") != nullptr && t.get("tip") == nullptr) {
    return r.fail(t.get("mode"), config::key_path(path, "mode"), "goes with tip only");
  }
  if (t.get("q") != nullptr) return joint_vector(r, t, path, "q", joints, p.q);
  if (const toml::node* n = t.get("rebalance")) {
    if (n->as_boolean() == nullptr || !n->as_boolean()->get()) {
      return r.fail(n, config::key_path(path, "rebalance"), "must be true (leave it out for q or tip)");
    }
    p.kind = SetPointKind::kRebalance;
    return true;
  }
  std::size_t got = 0;
  if (!r.numbers(t, config::toml_line(t), path, "tip", p.tip_m.data(), 3, got)) return false;
  for (std::size_t i = 0; i < 3; ++i) {
    if (std::fabs(p.tip_m[i]) > kMaxTipCoordinate_m) {
      return r.fail(t.get("tip"), config::key_path(path, "tip") + "[" + std::to_string(i) + "]",
                    "must be within +-83.886 m (TipSetPoint's range)");
    }
  }
  std::string mode = "stable";
  if (!text(r, t, path, "mode", false, mode)) return false;
  if (mode != "stable" && mode != "nearest") {
    return r.fail(t.get("mode"), config::key_path(path, "mode"), "must be \"stable\" or \"nearest\"");
  }
  p.kind = mode == "stable" ? SetPointKind::kTipStable : SetPointKind::kTipNearest;
  return true;
}

// [[key]] tables; nullptr when absent or (ok false) not an array of tables.
const toml::array* table_array(TomlReader& r, const toml::table& t, const char* key, bool& ok) {
  ok = true;
  const toml::node* n = t.get(key);
  if (n == nullptr) return nullptr;
  const toml::array* a = n->as_array();
  if (a == nullptr || !a->is_array_of_tables()) {
    ok = r.fail(n, key, std::string("must be an array of tables ([[") + key + "]])");
    return nullptr;
  }
  return a;
}

// The fault kinds are sim::FaultKind's (fault_window.hpp), so a new kind is known here too.
bool is_fault_name(const std::string& k) {
  sim::FaultKind kind = sim::FaultKind::kNone;
  return sim::parse_fault_kind(k.c_str(), kind) && kind != sim::FaultKind::kNone;
}

std::string fault_names() {
  std::string names;
  for (int i = 1; i < sim::kFaultKindCount; ++i) {
    names += (i > 1 ? ", " : "") + std::string(sim::to_string(static_cast<sim::FaultKind>(i)));
  }
  return names;
}

}  // namespace

bool load_scenario_file(const std::string& path, int joints, Scenario& out, config::ConfigError& err) {
  out = Scenario{};
  toml::table root;
  if (!config::parse_toml_file(path, root, err)) return false;
  TomlReader r(path, err);
  if (!r.only_keys(root, "", {"name", "description", "duration", "controller", "start", "payload", "payload_offset",
                              "slope_roll", "slope_pitch", "setpoint", "fault", "sensors"})) {
    return false;
  }
  const std::size_t slash = path.find_last_of('/');
  out.name = path.substr(slash == std::string::npos ? 0 : slash + 1);
  if (out.name.size() > 5 && out.name.compare(out.name.size() - 5, 5, ".toml") == 0) {
    out.name.resize(out.name.size() - 5);
  }
  std::string controller;
  double payload = -1;
  if (!text(r, root, "", "name", false, out.name) || !text(r, root, "", "description", false, out.description) ||
      !number(r, root, "", "duration", true, out.duration_s) || !text(r, root, "", "controller", false, controller) ||
      !joint_vector(r, root, "", "start", joints, out.start_q) || !number(r, root, "", "payload", false, payload) ||
      !number(r, root, "", "slope_roll", false, out.slope_roll_rad) ||
      !number(r, root, "", "slope_pitch", false, out.slope_pitch_rad)) {
    return false;
  }
  if (!(out.duration_s > 0) || out.duration_s > 3600) {
    return r.fail(root.get("duration"), "duration", "must be in (0, 3600] s");
  }
  if (!controller.empty()) {
    if (controller != "pd" && controller != "pd-gravity" && controller != "computed-torque") {
      return r.fail(root.get("controller"), "controller", "must be \"pd\", \"pd-gravity\" or \"computed-torque\"");
    }
    out.controller = controller;
  }
  if (root.get("payload") != nullptr) {
    if (payload < 0) return r.fail(root.get("payload"), "payload", "must be a non-negative mass [kg]");
    out.payload_kg = payload;
  }
  if (root.get("payload_offset") != nullptr) {
    std::array<double, 3> offset{};
    std::size_t got = 0;
    if (!r.numbers(root, 1, "", "payload_offset", offset.data(), 3, got)) return false;
    for (std::size_t i = 0; i < 3; ++i) {
      if (std::fabs(offset[i]) > 5.0) {
        return r.fail(root.get("payload_offset"), "payload_offset[" + std::to_string(i) + "]",
                      "must be within +-5 m of the tool frame");
      }
    }
    out.payload_offset_m = offset;
  }
  for (const char* key : {"slope_roll", "slope_pitch"}) {
    const double v = key[6] == 'r' ? out.slope_roll_rad : out.slope_pitch_rad;
    if (std::fabs(v) > 0.25) return r.fail(root.get(key), key, "must be within +-0.25 rad (the small-angle truck)");
  }
  if (!read_sensors(r, root, joints, out.sensors)) return false;
  bool ok = true;
  if (const toml::array* sps = table_array(r, root, "setpoint", ok)) {
    for (std::size_t k = 0; k < sps->size(); ++k) {
      const toml::table& t = *sps->get(k)->as_table();
      const std::string table_path = "setpoint[" + std::to_string(k) + "]";
      ScenarioSetPoint p;
      if (!r.only_keys(t, table_path, {"time", "q", "tip", "mode", "rebalance", "move_time"}) ||
          !number(r, t, table_path, "time", true, p.time_s) || !set_point_target(r, t, table_path, joints, p) ||
          !number(r, t, table_path, "move_time", false, p.move_time_s)) {
        return false;
      }
      if (p.time_s < 0 || (!out.set_points.empty() && p.time_s < out.set_points.back().time_s)) {
        return r.fail(t.get("time"), table_path + ".time", "must be >= 0 and not before the previous set point");
      }
      if (p.move_time_s < 0) return r.fail(t.get("move_time"), table_path + ".move_time", "must be >= 0");
      if (p.is_tip() && p.move_time_s > kMaxTipMoveTime_s) {
        return r.fail(t.get("move_time"), table_path + ".move_time", "must be <= 65.535 s (TipSetPoint's range)");
      }
      out.set_points.push_back(p);
    }
  }
  if (!ok) return false;
  if (const toml::array* faults = table_array(r, root, "fault", ok)) {
    for (std::size_t k = 0; k < faults->size(); ++k) {
      const toml::table& t = *faults->get(k)->as_table();
      const std::string table_path = "fault[" + std::to_string(k) + "]";
      ScenarioFault f;
      double joint = 1;
      if (!r.only_keys(t, table_path, {"kind", "start", "end", "joint", "magnitude"}) ||
          !text(r, t, table_path, "kind", true, f.kind) || !number(r, t, table_path, "start", true, f.start_s) ||
          !number(r, t, table_path, "end", true, f.end_s) || !number(r, t, table_path, "joint", false, joint) ||
          !number(r, t, table_path, "magnitude", false, f.magnitude)) {
        return false;
      }
      if (!is_fault_name(f.kind)) {
        return r.fail(t.get("kind"), table_path + ".kind",
                      "unknown fault '" + f.kind + "' (" + fault_names() + ")");
      }
      if (f.start_s < 0 || !(f.end_s > f.start_s)) {
        return r.fail(t.get("end"), table_path + ".end", "the fault must start at >= 0 s and end after it starts");
      }
      if (joint != std::floor(joint) || joint < 1 || joint > joints) {
        return r.fail(t.get("joint"), table_path + ".joint", "must be a joint number 1.." + std::to_string(joints));
      }
      f.joint = static_cast<int>(joint) - 1;
      out.faults.push_back(f);
    }
  }
  return ok;
}

}  // namespace boomrt::cli
