// Scenario files (TOML):
//
//   name = "lift-and-slew"          # optional (default: the file's name)
//   description = "..."             # optional
//   duration = 10.0                 # [s]
//   controller = "pd-gravity"       # optional: pd | pd-gravity | computed-torque
//   start = [0.0, 0.26, 0.0, 0.0, 0.0]
//   payload = 159.0                 # optional [kg], replaces [boom.payload] mass
//   slope_roll = 0.0                # optional [rad], truck attitude (ISO 8855)
//   slope_pitch = 0.0
//   [[setpoint]]                    # the operator's set points, in time order
//   time = 0.5                      # [s] when it is sent
//   q = [1.0, 0.26, 0.0, 0.0, 0.0]
//   move_time = 0.0                 # optional [s]; 0 = as fast as the limits allow
//   [[fault]]                       # optional faults to inject
//   kind = "sensor-silence"         # see `boomrt sim --help`
//   start = 2.0                     # [s]
//   end = 2.5                       # [s]
//   joint = 1                       # optional, 1-based (angle-jump)
//   magnitude = 0.0                 # optional (angle-jump [rad|m], counter-jump [counts], flood [frames])
#include <cmath>
#include <initializer_list>
#include <string_view>

#include <toml++/toml.h>

#include "scenario.hpp"

namespace boomrt::cli {
namespace {

class ScenarioReader {
 public:
  ScenarioReader(const std::string& file, config::ConfigError& err) : file_(file), err_(err) {}

  bool fail(const toml::node* n, const std::string& path, const std::string& message) {
    err_.file = file_;
    err_.line = n != nullptr ? static_cast<int>(n->source().begin.line) : 0;
    err_.key_path = path;
    err_.message = message;
    return false;
  }

  bool only_keys(const toml::table& t, const std::string& prefix, std::initializer_list<std::string_view> allowed) {
    for (const auto& [key, node] : t) {
      bool known = false;
      std::string list;
      for (std::string_view a : allowed) {
        known = known || key.str() == a;
        list += (list.empty() ? "" : ", ") + std::string(a);
      }
      if (!known) return fail(&node, prefix + std::string(key.str()), "unknown key (allowed here: " + list + ")");
    }
    return true;
  }

  // A finite number (integer or float). `required` false leaves `out` as it is when absent.
  bool number(const toml::table& t, const std::string& prefix, const char* key, bool required, double& out) {
    const toml::node* n = t.get(key);
    if (n == nullptr) return required ? fail(&t, prefix + key, "missing key") : true;
    if (const auto v = n->value<double>(); v && (n->is_floating_point() || n->is_integer())) {
      if (!std::isfinite(*v)) return fail(n, prefix + key, "must be a finite number");
      out = *v;
      return true;
    }
    return fail(n, prefix + key, "must be a number");
  }

  bool text(const toml::table& t, const std::string& prefix, const char* key, bool required, std::string& out) {
    const toml::node* n = t.get(key);
    if (n == nullptr) return required ? fail(&t, prefix + key, "missing key") : true;
    if (!n->is_string()) return fail(n, prefix + key, "must be a string");
    out = *n->value<std::string>();
    return true;
  }

  bool vector(const toml::table& t, const std::string& prefix, const char* key, int joints, std::vector<double>& out) {
    const toml::node* n = t.get(key);
    if (n == nullptr) return fail(&t, prefix + key, "missing key");
    const toml::array* a = n->as_array();
    if (a == nullptr) return fail(n, prefix + key, "must be an array of " + std::to_string(joints) + " numbers");
    if (a->size() != static_cast<std::size_t>(joints)) {
      return fail(n, prefix + key,
                  "has " + std::to_string(a->size()) + " entries; the machine has " + std::to_string(joints) +
                      " joints");
    }
    out.clear();
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node& e = *a->get(i);
      const auto v = e.value<double>();
      if (!v || !(e.is_floating_point() || e.is_integer()) || !std::isfinite(*v)) {
        return fail(&e, prefix + key + "[" + std::to_string(i) + "]", "must be a finite number");
      }
      out.push_back(*v);
    }
    return true;
  }

  const toml::array* table_array(const toml::table& t, const char* key, bool& ok) {
    ok = true;
    const toml::node* n = t.get(key);
    if (n == nullptr) return nullptr;
    const toml::array* a = n->as_array();
    if (a == nullptr || !a->is_array_of_tables()) {
      ok = fail(n, key, std::string("must be an array of tables ([[") + key + "]])");
      return nullptr;
    }
    return a;
  }

 private:
  std::string file_;
  config::ConfigError& err_;
};

bool is_fault_name(const std::string& k) {
  for (const char* n : {"sensor-silence", "frozen-counter", "counter-jump", "crc-corruption", "angle-jump",
                        "command-flood", "bus-down", "ecu-stall"}) {
    if (k == n) return true;
  }
  return false;
}

}  // namespace

bool load_scenario_file(const std::string& path, int joints, Scenario& out, config::ConfigError& err) {
  out = Scenario{};
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    err.file = path;
    err.line = static_cast<int>(e.source().begin.line);
    err.key_path.clear();
    err.message = std::string("TOML syntax error: ") + std::string(e.description());
    return false;
  }
  ScenarioReader r(path, err);
  if (!r.only_keys(root, "", {"name", "description", "duration", "controller", "start", "payload", "slope_roll",
                              "slope_pitch", "setpoint", "fault"})) {
    return false;
  }
  const std::size_t slash = path.find_last_of('/');
  out.name = path.substr(slash == std::string::npos ? 0 : slash + 1);
  if (out.name.size() > 5 && out.name.compare(out.name.size() - 5, 5, ".toml") == 0) {
    out.name.resize(out.name.size() - 5);
  }
  std::string controller;
  double payload = -1;
  if (!r.text(root, "", "name", false, out.name) || !r.text(root, "", "description", false, out.description) ||
      !r.number(root, "", "duration", true, out.duration_s) || !r.text(root, "", "controller", false, controller) ||
      !r.vector(root, "", "start", joints, out.start_q) || !r.number(root, "", "payload", false, payload) ||
      !r.number(root, "", "slope_roll", false, out.slope_roll_rad) ||
      !r.number(root, "", "slope_pitch", false, out.slope_pitch_rad)) {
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
  for (const char* key : {"slope_roll", "slope_pitch"}) {
    const double v = key[6] == 'r' ? out.slope_roll_rad : out.slope_pitch_rad;
    if (std::fabs(v) > 0.25) return r.fail(root.get(key), key, "must be within +-0.25 rad (the small-angle truck)");
  }
  bool ok = true;
  if (const toml::array* sps = r.table_array(root, "setpoint", ok)) {
    for (std::size_t k = 0; k < sps->size(); ++k) {
      const toml::table& t = *sps->get(k)->as_table();
      const std::string prefix = "setpoint[" + std::to_string(k) + "].";
      ScenarioSetPoint p;
      if (!r.only_keys(t, prefix, {"time", "q", "move_time"}) || !r.number(t, prefix, "time", true, p.time_s) ||
          !r.vector(t, prefix, "q", joints, p.q) || !r.number(t, prefix, "move_time", false, p.move_time_s)) {
        return false;
      }
      if (p.time_s < 0 || (!out.set_points.empty() && p.time_s < out.set_points.back().time_s)) {
        return r.fail(t.get("time"), prefix + "time", "must be >= 0 and not before the previous set point");
      }
      if (p.move_time_s < 0) return r.fail(t.get("move_time"), prefix + "move_time", "must be >= 0");
      out.set_points.push_back(p);
    }
  }
  if (!ok) return false;
  if (const toml::array* faults = r.table_array(root, "fault", ok)) {
    for (std::size_t k = 0; k < faults->size(); ++k) {
      const toml::table& t = *faults->get(k)->as_table();
      const std::string prefix = "fault[" + std::to_string(k) + "].";
      ScenarioFault f;
      double joint = 1;
      if (!r.only_keys(t, prefix, {"kind", "start", "end", "joint", "magnitude"}) ||
          !r.text(t, prefix, "kind", true, f.kind) || !r.number(t, prefix, "start", true, f.start_s) ||
          !r.number(t, prefix, "end", true, f.end_s) || !r.number(t, prefix, "joint", false, joint) ||
          !r.number(t, prefix, "magnitude", false, f.magnitude)) {
        return false;
      }
      if (!is_fault_name(f.kind)) {
        return r.fail(t.get("kind"), prefix + "kind",
                      "unknown fault '" + f.kind +
                          "' (sensor-silence, frozen-counter, counter-jump, crc-corruption, angle-jump, "
                          "command-flood, bus-down, ecu-stall)");
      }
      if (f.start_s < 0 || !(f.end_s > f.start_s)) {
        return r.fail(t.get("end"), prefix + "end", "the fault must start at >= 0 s and end after it starts");
      }
      if (joint != std::floor(joint) || joint < 1 || joint > joints) {
        return r.fail(t.get("joint"), prefix + "joint", "must be a joint number 1.." + std::to_string(joints));
      }
      f.joint = static_cast<int>(joint) - 1;
      out.faults.push_back(f);
    }
  }
  return ok;
}

}  // namespace boomrt::cli
