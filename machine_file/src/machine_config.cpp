#include "boomrt/machine_file/machine_config.hpp"

#include <sstream>
#include <string_view>

#include "boomrt/can/j1939_id.hpp"
#include "boomrt/machine_file/toml_reader.hpp"

namespace boomrt::config {
namespace {

// For messages about values a user typed: 6 significant digits (0.05, not 0.05000000000000001).
std::string fmt_short(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Three numbers; an optional key that is absent keeps `out`.
bool vec3(TomlReader& r, const toml::table& t, int table_line, const std::string& table_path, std::string_view key,
          Vec3<double>& out, bool required = true) {
  double v[3] = {out.x(), out.y(), out.z()};
  std::size_t got = 0;
  if (!r.numbers(t, table_line, table_path, key, v, 3, got, 0, required)) return false;
  if (got == 3) out = Vec3<double>(v[0], v[1], v[2]);
  return true;
}

const toml::array* joints_array(TomlReader& r, const toml::table& root, const toml::table& boom,
                                int boom_line) {
  const toml::node* n = boom.get("joints");
  if (n == nullptr) {
    r.fail(boom_line, "boom.joints", "missing: at least one [[boom.joints]] table");
    return nullptr;
  }
  if (!n->is_array_of_tables()) {
    r.fail(n, "boom.joints", "expected [[boom.joints]] tables, got " + toml_type_name(*n));
    return nullptr;
  }
  (void)root;
  return n->as_array();
}

bool read_body(TomlReader& r, const toml::table& jt, int line, const std::string& path,
               RigidBody<double>& body) {
  if (!r.positive(jt, line, path, "mass", body.mass_kg)) return false;
  if (!vec3(r, jt, line, path, "com", body.com_m)) return false;
  double in[6] = {};
  std::size_t got = 0;
  if (!r.numbers(jt, line, path, "inertia", in, 3, got, 6)) return false;
  Mat3<double> I;
  if (got == 3) {
    I << in[0], 0, 0, 0, in[1], 0, 0, 0, in[2];
  } else {  // Ixx Iyy Izz Ixy Ixz Iyz
    I << in[0], in[3], in[4], in[3], in[1], in[5], in[4], in[5], in[2];
  }
  body.inertia_com_kgm2 = I;
  const ModelError e = check_body(body);
  if (e != ModelError::kOk) {
    const char* key = e == ModelError::kMassNotPositive ? "mass" : "inertia";
    return r.fail(jt.get(key), key_path(path, key), to_string(e));
  }
  return true;
}

bool read_dh(TomlReader& r, const toml::table& t, int line, const std::string& path,
             DhPlacement<double>& dh, bool all_required) {
  return r.number(t, line, path, "alpha", dh.alpha_rad, all_required) &&
         r.number(t, line, path, "a", dh.a_m, true) &&
         r.number(t, line, path, "d", dh.d_m, all_required) &&
         r.number(t, line, path, "theta", dh.theta_rad, false);
}

template <int N>
bool read_joint(TomlReader& r, const toml::table& jt, int index, MachineConfig<N>& out) {
  const int line = toml_line(jt);
  const std::string path = "boom.joints[" + std::to_string(index) + "]";
  if (!r.only_keys(jt, path, {"name", "type", "alpha", "a", "d", "theta", "axis", "limits", "mass",
                              "com", "inertia"})) {
    return false;
  }
  JointParams<double>& j = out.boom.joints[static_cast<std::size_t>(index)];
  std::string& name = out.joint_names[static_cast<std::size_t>(index)];
  if (!r.string(jt, line, path, "name", name)) return false;
  std::string type;
  if (!r.string(jt, line, path, "type", type)) return false;
  if (type == "revolute") {
    j.type = JointType::kRevolute;
    if (const toml::node* ax = jt.get("axis")) {
      return r.fail(ax, path + ".axis",
                    "only prismatic joints take an axis (revolute joints turn about z)");
    }
  } else if (type == "prismatic") {
    j.type = JointType::kPrismatic;
    j.axis = Vec3<double>(0, 0, 1);
    if (!vec3(r, jt, line, path, "axis", j.axis, false)) return false;
    if (!(j.axis.norm() > 1e-9)) {
      return r.fail(jt.get("axis"), path + ".axis", "prismatic axis has zero length");
    }
  } else {
    return r.fail(jt.get("type"), path + ".type",
                  "expected \"revolute\" or \"prismatic\", got \"" + type + "\"");
  }
  if (!read_dh(r, jt, line, path, j.dh, true)) return false;
  double lim[2] = {};
  std::size_t got = 0;
  if (!r.numbers(jt, line, path, "limits", lim, 2, got)) return false;
  if (lim[0] > lim[1]) {
    return r.fail(jt.get("limits"), path + ".limits",
                  "min > max (" + exact_text(lim[0]) + " > " + exact_text(lim[1]) + ")");
  }
  j.q_min = lim[0];
  j.q_max = lim[1];
  return read_body(r, jt, line, path, j.body);
}

bool read_axle(TomlReader& r, const toml::table& truck, int truck_line, const char* key,
               truck::AxleParams<double>& axle) {
  const std::string path = std::string("truck.") + key;
  const toml::table* t = r.table(truck, truck_line, "truck", key, true);
  if (t == nullptr) return false;
  const int line = toml_line(*t);
  return r.only_keys(*t, path, {"track", "unsprung_mass", "spring_rate", "damping", "tire_rate",
                                "tire_damping"}) &&
         r.positive(*t, line, path, "track", axle.track_m) &&
         r.positive(*t, line, path, "unsprung_mass", axle.unsprung_mass_kg) &&
         r.positive(*t, line, path, "spring_rate", axle.spring_rate_Npm) &&
         r.non_negative(*t, line, path, "damping", axle.damping_Nspm) &&
         r.positive(*t, line, path, "tire_rate", axle.tire_rate_Npm) &&
         r.non_negative(*t, line, path, "tire_damping", axle.tire_damping_Nspm);
}

bool read_stability(TomlReader& r, const toml::table& truck, int truck_line,
                    truck::StabilityThresholds<double>& thr) {
  const toml::table* t = r.table(truck, truck_line, "truck", "stability", false);
  if (t == nullptr) return true;  // the documented defaults of StabilityThresholds
  const int line = toml_line(*t);
  const std::string path = "truck.stability";
  auto optional = [&](std::string_view key, double& out) {
    return t->get(key) == nullptr || r.non_negative(*t, line, path, key, out);
  };
  return r.only_keys(*t, path, {"min_load_ratio", "min_cop_margin", "min_force_angle"}) &&
         optional("min_load_ratio", thr.min_load_ratio) && optional("min_cop_margin", thr.min_cop_margin_m) &&
         optional("min_force_angle", thr.min_force_angle_Nrad);
}

bool read_truck(TomlReader& r, const toml::table& root, truck::TruckParams<double>& truck,
                truck::StabilityThresholds<double>& thr) {
  const toml::table* t = r.table(root, 1, "", "truck", true);
  if (t == nullptr) return false;
  const int line = toml_line(*t);
  if (!(r.only_keys(*t, "truck", {"sprung_mass", "cg_to_front_axle", "cg_to_rear_axle", "cg_height",
                                  "roll_inertia", "pitch_inertia", "front", "rear", "stability"}) &&
        r.positive(*t, line, "truck", "sprung_mass", truck.sprung_mass_kg) &&
        r.positive(*t, line, "truck", "cg_to_front_axle", truck.cg_to_front_axle_m) &&
        r.positive(*t, line, "truck", "cg_to_rear_axle", truck.cg_to_rear_axle_m) &&
        r.positive(*t, line, "truck", "cg_height", truck.cg_height_m) &&
        r.positive(*t, line, "truck", "roll_inertia", truck.roll_inertia_kgm2) &&
        r.positive(*t, line, "truck", "pitch_inertia", truck.pitch_inertia_kgm2) &&
        read_axle(r, *t, line, "front", truck.front) && read_axle(r, *t, line, "rear", truck.rear) &&
        read_stability(r, *t, line, thr))) {
    return false;
  }
  // The truck model's own checks are the last word.
  truck::TruckField field = truck::TruckField::kNone;
  const truck::TruckError e = truck::check_truck(truck, &field);
  if (e != truck::TruckError::kOk) {
    return r.fail(line, truck::truck_field_key(field), truck::truck_error_message(e));
  }
  truck::ThresholdField tf = truck::ThresholdField::kNone;
  const truck::TruckError te = truck::check_thresholds(thr, &tf);
  if (te != truck::TruckError::kOk) {
    return r.fail(line, truck::threshold_field_key(tf), truck::truck_error_message(te));
  }
  return true;
}

// A per-joint array of numbers, each > 0 (optional: `out` kept when absent).
template <int N>
bool positive_per_joint(TomlReader& r, const toml::table& t, int line, const std::string& path, std::string_view key,
                        std::array<double, N>& out) {
  if (t.get(key) == nullptr) return true;
  std::array<double, N> v = out;
  std::size_t got = 0;
  if (!r.numbers(t, line, path, key, v.data(), N, got)) return false;
  for (int i = 0; i < N; ++i) {
    const double x = v[static_cast<std::size_t>(i)];
    if (!(x > 0)) {
      return r.fail(t.get(key), key_path(path, key) + "[" + std::to_string(i) + "]",
                    "must be positive (got " + exact_text(x) + ")");
    }
  }
  out = v;
  return true;
}

// The same into a core vector: the core's value stands unless the file states one.
template <int N>
bool positive_per_joint(TomlReader& r, const toml::table& t, int line, const std::string& path, std::string_view key,
                        VecN<double, N>& out) {
  std::array<double, N> v{};
  for (int i = 0; i < N; ++i) v[static_cast<std::size_t>(i)] = out[i];
  if (!positive_per_joint<N>(r, t, line, path, key, v)) return false;
  for (int i = 0; i < N; ++i) out[i] = v[static_cast<std::size_t>(i)];
  return true;
}

bool optional_positive(TomlReader& r, const toml::table& t, int line, const std::string& path, std::string_view key,
                       double& out) {
  return t.get(key) == nullptr || r.positive(t, line, path, key, out);
}

// A key of the tick-count era, renamed when the thresholds became seconds: named
// with its replacement (the old value at 1 kHz), not refused as merely unknown.
struct RenamedTickKey {
  const char* old_key;
  const char* new_key;
};

bool refuse_tick_keys(TomlReader& r, const toml::table& t, const std::string& path,
                      std::initializer_list<RenamedTickKey> renamed) {
  for (const RenamedTickKey& k : renamed) {
    const toml::node* n = t.get(k.old_key);
    if (n == nullptr) continue;
    std::string was;
    if (const auto* v = n->as_integer()) was = " (" + std::to_string(v->get()) + " ticks at 1 kHz = " +
                                               fmt_short(static_cast<double>(v->get()) * 1e-3) + " s)";
    return r.fail(n, key_path(path, k.old_key),
                  std::string("thresholds are in seconds now: use ") + k.new_key + " [s]" + was);
  }
  return true;
}

// A duration [s]: positive and finite, or absent (the default stands).
bool optional_seconds(TomlReader& r, const toml::table& t, int line, const std::string& path, std::string_view key,
                      double& out) {
  return t.get(key) == nullptr || r.positive(t, line, path, key, out);
}

template <int N>
bool read_control_estimator(TomlReader& r, const toml::table& control, int control_line, ControlSection<N>& c) {
  const toml::table* t = r.table(control, control_line, "control", "estimator", false);
  if (t == nullptr) return true;
  const int line = toml_line(*t);
  const std::string path = "control.estimator";
  control::ReactionTimes& rt = c.reaction;
  return refuse_tick_keys(r, *t, path, {{"max_rejects", "lost_after"}, {"reacquire_after_missed", "reacquire_after"}}) &&
         r.only_keys(*t, path, {"bandwidth", "max_step", "lost_after", "reacquire_after"}) &&
         positive_per_joint<N>(r, *t, line, path, "bandwidth", c.executive.estimator.bandwidth_hz) &&
         positive_per_joint<N>(r, *t, line, path, "max_step", c.executive.estimator.max_step) &&
         optional_seconds(r, *t, line, path, "lost_after", rt.estimator_lost_after_s) &&
         optional_seconds(r, *t, line, path, "reacquire_after", rt.estimator_reacquire_after_s);
}

template <int N>
bool read_control_reference(TomlReader& r, const toml::table& control, int control_line, ControlSection<N>& c) {
  const toml::table* t = r.table(control, control_line, "control", "reference", false);
  if (t == nullptr) return true;
  const int line = toml_line(*t);
  const std::string path = "control.reference";
  control::ReferenceLimits<double, N>& l = c.executive.reference;
  return r.only_keys(*t, path, {"qd_max", "qdd_max"}) && positive_per_joint<N>(r, *t, line, path, "qd_max", l.qd_max) &&
         positive_per_joint<N>(r, *t, line, path, "qdd_max", l.qdd_max);
}

template <int N>
bool read_control_envelope(TomlReader& r, const toml::table& control, int control_line, ControlSection<N>& c) {
  const toml::table* t = r.table(control, control_line, "control", "envelope", false);
  if (t == nullptr) return true;
  const int line = toml_line(*t);
  const std::string path = "control.envelope";
  control::EnvelopeConfig<double>& e = c.executive.envelope;
  if (!r.only_keys(*t, path, {"warning_margin", "limit_margin", "lookahead"})) return false;
  if (t->get("warning_margin") && !r.number(*t, line, path, "warning_margin", e.warning_margin)) return false;
  if (t->get("limit_margin") && !r.number(*t, line, path, "limit_margin", e.limit_margin)) return false;
  if (t->get("lookahead") && !r.non_negative(*t, line, path, "lookahead", c.executive.envelope_lookahead_s)) return false;
  if (!(e.warning_margin > e.limit_margin)) {
    const char* key = t->get("warning_margin") ? "warning_margin" : "limit_margin";
    return r.fail(t->get(key), key_path(path, key),
                  "warning_margin (" + fmt_short(e.warning_margin) + ") must exceed limit_margin (" +
                      fmt_short(e.limit_margin) +
                      ")");
  }
  return true;
}

template <int N>
bool read_control_supervision(TomlReader& r, const toml::table& control, int control_line, ControlSection<N>& c) {
  const toml::table* t = r.table(control, control_line, "control", "supervision", false);
  if (t == nullptr) return true;
  const int line = toml_line(*t);
  const std::string path = "control.supervision";
  control::SupervisionConfig<double, N>& s = c.executive.supervision;
  return r.only_keys(*t, path, {"tracking_error_max", "tracking_time", "saturation_time", "hold_time"}) &&
         positive_per_joint<N>(r, *t, line, path, "tracking_error_max", s.tracking_error_max) &&
         optional_positive(r, *t, line, path, "tracking_time", s.tracking_time_s) &&
         optional_positive(r, *t, line, path, "saturation_time", s.saturation_time_s) &&
         optional_positive(r, *t, line, path, "hold_time", c.reaction.supervision_hold_s);
}

template <int N>
bool read_control_payload(TomlReader& r, const toml::table& control, int control_line, ControlSection<N>& c) {
  const toml::table* t = r.table(control, control_line, "control", "payload", false);
  if (t == nullptr) return true;
  const int line = toml_line(*t);
  const std::string path = "control.payload";
  control::PayloadBeliefConfig<double>& b = c.executive.payload;
  control::PayloadEstimatorConfig<double, N>& e = c.executive.payload_estimator;
  control::PayloadTimes& times = c.payload_times;
  if (!(r.only_keys(*t, path, {"estimate", "hold_until_weighed", "rated_kg", "overload_factor", "effort_sigma", "memory", "min_data_time",
                               "rest_qd_max", "rest_qdd_max", "estimate_offset"}) &&
        r.boolean(*t, path, "estimate", b.estimate) &&
        r.boolean(*t, path, "hold_until_weighed", b.hold_until_weighed) &&
        r.boolean(*t, path, "estimate_offset", e.estimate_offset_x) &&
        (t->get("rated_kg") == nullptr || r.non_negative(*t, line, path, "rated_kg", b.rated_kg)) &&
        optional_positive(r, *t, line, path, "overload_factor", b.overload_factor) &&
        positive_per_joint<N>(r, *t, line, path, "effort_sigma", c.payload_effort_sigma) &&
        optional_positive(r, *t, line, path, "memory", times.memory_s) &&
        optional_positive(r, *t, line, path, "min_data_time", times.min_data_time_s) &&
        positive_per_joint<N>(r, *t, line, path, "rest_qd_max", e.qd_max) &&
        positive_per_joint<N>(r, *t, line, path, "rest_qdd_max", e.qdd_max))) {
    return false;
  }
  if (b.overload_factor < 1) {
    return r.fail(t->get("overload_factor"), key_path(path, "overload_factor"),
                  "must be at least 1 (got " + fmt_short(b.overload_factor) + ")");
  }
  // The estimate must be able to become valid: min_data_time below the memory's
  // saturation (the forgotten data sum to at most memory / 0.01 s samples).
  if (!(times.min_data_time_s < times.memory_s)) {
    const char* key = t->get("min_data_time") ? "min_data_time" : "memory";
    return r.fail(t->get(key), key_path(path, key),
                  "min_data_time (" + fmt_short(times.min_data_time_s) + " s) must be below memory (" +
                      fmt_short(times.memory_s) + " s)");
  }
  return true;
}

template <int N>
bool read_control_fault(TomlReader& r, const toml::table& control, int control_line, ControlSection<N>& c) {
  const toml::table* t = r.table(control, control_line, "control", "fault", false);
  const std::string path = "control.fault";
  control::ReactionTimes& rt = c.reaction;
  if (t != nullptr) {
    const int line = toml_line(*t);
    if (!(refuse_tick_keys(r, *t, path,
                           {{"startup_timeout_ticks", "startup_timeout"},
                            {"init_valid_ticks", "init_valid_time"},
                            {"stale_after_ticks", "stale_after"},
                            {"recover_valid_ticks", "recover_valid_time"},
                            {"hold_max_ticks", "hold_max"},
                            {"overrun_window_ticks", "overrun_window"},
                            {"input_max_age_ticks", "input_max_age"}}) &&
          r.only_keys(*t, path, {"startup_timeout", "init_valid_time", "stale_after", "recover_valid_time", "hold_max",
                                 "overrun_window", "overrun_limit", "input_max_age"}) &&
          optional_seconds(r, *t, line, path, "startup_timeout", rt.startup_timeout_s) &&
          optional_seconds(r, *t, line, path, "init_valid_time", rt.init_valid_s) &&
          optional_seconds(r, *t, line, path, "stale_after", rt.stale_after_s) &&
          optional_seconds(r, *t, line, path, "recover_valid_time", rt.recover_valid_s) &&
          optional_seconds(r, *t, line, path, "hold_max", rt.hold_max_s) &&
          optional_seconds(r, *t, line, path, "overrun_window", rt.overrun_window_s) &&
          r.ticks(*t, path, "overrun_limit", rt.overrun_limit, control::FaultMonitor::kMaxOverrunWindowTicks) &&
          (t->get("input_max_age") == nullptr ||
           r.non_negative(*t, line, path, "input_max_age", rt.input_max_age_s)))) {
      return false;
    }
  }
  // The rules that hold at every rate, in seconds, blamed on the key that breaks
  // them (or the table, when both keys took their defaults). What depends on the rate
  // (the overrun window's 4096 ticks, overrun_limit within the window's ticks) the
  // executive checks when it is configured for its period.
  const auto blame = [&](const char* key, const char* otherwise, const std::string& message) {
    const toml::node* n = t == nullptr ? nullptr : t->get(key);
    if (n == nullptr && t != nullptr) {
      key = otherwise;
      n = t->get(key);
    }
    if (n != nullptr) return r.fail(n, key_path(path, key), message);
    return r.fail(t != nullptr ? toml_line(*t) : control_line, key_path(path, key), message);
  };
  // The estimator's count of ticks without a sample stops at reacquire_after
  // ([control.estimator] is read first): an age at or beyond it would never call input stale.
  if (!(rt.input_max_age_s < rt.estimator_reacquire_after_s)) {
    return blame("input_max_age", "input_max_age",
                 "input_max_age (" + fmt_short(rt.input_max_age_s) +
                     " s) must be below control.estimator.reacquire_after (" +
                     fmt_short(rt.estimator_reacquire_after_s) + " s)");
  }
  if (!(rt.init_valid_s < rt.startup_timeout_s)) {
    return blame("init_valid_time", "startup_timeout",
                 "init_valid_time (" + fmt_short(rt.init_valid_s) + " s) must be below startup_timeout (" +
                     fmt_short(rt.startup_timeout_s) + " s): RUN could never be reached");
  }
  if (rt.overrun_window_s > 4.096) {
    return blame("overrun_window", "overrun_window",
                 "must be at most 4.096 s (the fault monitor keeps 4096 ticks of overruns: 4.096 s at 1 kHz), got " +
                     fmt_short(rt.overrun_window_s) + " s");
  }
  return true;
}

template <int N>
bool read_control(TomlReader& r, const toml::table& root, MachineConfig<N>& cfg) {
  ControlSection<N>& control = cfg.control;
  const toml::table* t = r.table(root, 1, "", "control", true);
  if (t == nullptr) return false;
  const int line = toml_line(*t);
  if (!r.only_keys(*t, "control", {"law", "kp", "kd", "effort_max", "ct_natural_frequency",
                                   "compensate_truck_lean", "estimator", "reference", "envelope", "fault",
                                   "supervision", "payload"})) {
    return false;
  }
  ecu::ExecutiveConfig<double, N>& e = control.executive;
  if (!r.boolean(*t, "control", "compensate_truck_lean", e.compensate_truck_lean)) return false;
  if (const toml::node* law = t->get("law")) {
    std::string name;
    if (!r.string(*t, line, "control", "law", name)) return false;
    if (!ecu::controller_kind_from(name.c_str(), e.controller)) {
      return r.fail(law, "control.law",
                    "expected \"pd\", \"pd-gravity\" or \"computed-torque\", got \"" + name + "\"");
    }
  }
  std::size_t got = 0;
  if (!r.numbers(*t, line, "control", "kp", control.kp.data(), N, got)) return false;
  if (!r.numbers(*t, line, "control", "kd", control.kd.data(), N, got)) return false;
  for (int i = 0; i < N; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (control.kp[k] < 0 || control.kd[k] < 0) {
      const char* key = control.kp[k] < 0 ? "kp" : "kd";
      return r.fail(t->get(key), "control." + std::string(key) + "[" + std::to_string(i) + "]",
                    "gains must not be negative");
    }
  }
  // Reference rate limits default by joint type.
  for (int i = 0; i < N; ++i) {
    const JointType type = cfg.boom.joints[static_cast<std::size_t>(i)].type;
    e.reference.qd_max[i] = ecu::default_qd_max<double>(type);
    e.reference.qdd_max[i] = ecu::default_qdd_max<double>(type);
  }
  return positive_per_joint<N>(r, *t, line, "control", "effort_max", e.effort_max) &&
         optional_positive(r, *t, line, "control", "ct_natural_frequency", control.ct_natural_frequency) &&
         read_control_estimator<N>(r, *t, line, control) && read_control_reference<N>(r, *t, line, control) &&
         read_control_envelope<N>(r, *t, line, control) && read_control_fault<N>(r, *t, line, control) &&
         read_control_supervision<N>(r, *t, line, control) && read_control_payload<N>(r, *t, line, control);
}

// [sensors.tilt]: every key optional; times in s, angles in rad, rates in rad/s.
bool read_sensors(TomlReader& r, const toml::table& root, TiltSensorSection& tilt) {
  const toml::table* sensors = r.table(root, 1, "", "sensors", false);
  if (sensors == nullptr) return true;
  if (!r.only_keys(*sensors, "sensors", {"tilt"})) return false;
  const toml::table* t = r.table(*sensors, toml_line(*sensors), "sensors", "tilt", false);
  if (t == nullptr) return true;
  const int line = toml_line(*t);
  const std::string path = "sensors.tilt";
  if (!(r.only_keys(*t, path, {"present", "source_address", "timeout", "max_angle", "max_rate", "hold_after"}) &&
        r.boolean(*t, path, "present", tilt.present) &&
        optional_positive(r, *t, line, path, "timeout", tilt.timeout_s) &&
        optional_positive(r, *t, line, path, "max_angle", tilt.max_angle_rad) &&
        optional_positive(r, *t, line, path, "max_rate", tilt.max_rate_radps) &&
        optional_positive(r, *t, line, path, "hold_after", tilt.hold_after_s))) {
    return false;
  }
  if (const toml::node* sa = t->get("source_address")) {
    const std::string at = key_path(path, "source_address");
    if (!sa->is_integer()) return r.fail(sa, at, "expected an integer, got " + toml_type_name(*sa));
    // J1939: 0..253 are addresses; 254 is the null address, 255 global.
    const std::int64_t v = sa->as_integer()->get();
    if (v < 0 || v > 253) return r.fail(sa, at, "must be a J1939 address in [0, 253] (got " + std::to_string(v) + ")");
    const can::CanAddressing nodes{};  // boomrt's own nodes (docs/can.md)
    if (v == nodes.ecu_source_address || v == nodes.boom_sensor_source_address || v == nodes.operator_source_address) {
      return r.fail(sa, at, "is a boomrt node's address (" + std::to_string(v) + "): two senders may not share one");
    }
    tilt.source_address = static_cast<std::uint8_t>(v);
  }
  // SSI2 carries +-250 deg; the checks only make sense within a quarter turn.
  if (tilt.max_angle_rad > 1.5707963267948966) {
    return r.fail(t->get("max_angle"), key_path(path, "max_angle"),
                  "must be at most pi/2 rad (got " + fmt_short(tilt.max_angle_rad) + ")");
  }
  // Microseconds in a 64-bit count, and at least one SSI2 period of 10 ms.
  for (const char* key : {"timeout", "hold_after"}) {
    const double v = key[0] == 't' ? tilt.timeout_s : tilt.hold_after_s;
    if (v > 1.0e6) return r.fail(t->get(key), key_path(path, key), "must be at most 1e6 s (got " + fmt_short(v) + ")");
  }
  if (tilt.timeout_s < 0.01) {
    return r.fail(t->get("timeout"), key_path(path, "timeout"),
                  "must be at least the sensor's 0.01 s period (got " + fmt_short(tilt.timeout_s) + ")");
  }
  return true;
}

}  // namespace

bool read_joint_count(const std::string& path, int& count, ConfigError& err) {
  toml::table root;
  if (!parse_toml_file(path, root, err)) return false;
  TomlReader r(path, err);
  const toml::table* boom = r.table(root, 1, "", "boom", true);
  if (boom == nullptr) return false;
  const toml::array* joints = joints_array(r, root, *boom, toml_line(*boom));
  if (joints == nullptr) return false;
  count = static_cast<int>(joints->size());
  return true;
}

template <int N>
bool load_machine(const std::string& path, MachineConfig<N>& out, ConfigError& err) {
  toml::table root;
  if (!parse_toml_file(path, root, err)) return false;
  TomlReader r(path, err);
  MachineConfig<N> cfg;
  cfg.path = path;
  if (!r.only_keys(root, "", {"environment", "boom", "truck", "control", "sensors"})) return false;

  if (const toml::table* env = r.table(root, 1, "", "environment", false)) {
    if (!r.only_keys(*env, "environment", {"gravity"})) return false;
    if (!r.positive(*env, toml_line(*env), "environment", "gravity", cfg.boom.gravity_mps2)) return false;
    cfg.truck.gravity_mps2 = cfg.boom.gravity_mps2;
  }

  const toml::table* boom = r.table(root, 1, "", "boom", true);
  if (boom == nullptr) return false;
  const int boom_line = toml_line(*boom);
  if (!r.only_keys(*boom, "boom", {"mount", "joints", "tool", "payload"})) return false;

  const toml::table* mount = r.table(*boom, boom_line, "boom", "mount", true);
  if (mount == nullptr) return false;
  if (!r.only_keys(*mount, "boom.mount", {"position", "yaw"}) ||
      !vec3(r, *mount, toml_line(*mount), "boom.mount", "position", cfg.boom.mount.position_m) ||
      !r.number(*mount, toml_line(*mount), "boom.mount", "yaw", cfg.boom.mount.yaw_rad, false)) {
    return false;
  }

  const toml::array* joints = joints_array(r, root, *boom, boom_line);
  if (joints == nullptr) return false;
  if (static_cast<int>(joints->size()) != N) {
    return r.fail(boom->get("joints"), "boom.joints",
                  "this build expects " + std::to_string(N) + " joints, the file has " +
                      std::to_string(joints->size()));
  }
  for (int i = 0; i < N; ++i) {
    if (!read_joint(r, *(*joints)[static_cast<std::size_t>(i)].as_table(), i, cfg)) return false;
  }

  const toml::table* tool = r.table(*boom, boom_line, "boom", "tool", true);
  if (tool == nullptr) return false;
  if (!r.only_keys(*tool, "boom.tool", {"alpha", "a", "d", "theta"}) ||
      !read_dh(r, *tool, toml_line(*tool), "boom.tool", cfg.boom.tool, false)) {
    return false;
  }

  const toml::table* payload = r.table(*boom, boom_line, "boom", "payload", true);
  if (payload == nullptr) return false;
  const int pl_line = toml_line(*payload);
  if (!r.only_keys(*payload, "boom.payload", {"mass", "offset"}) ||
      !r.number(*payload, pl_line, "boom.payload", "mass", cfg.boom.payload.mass_kg) ||
      !vec3(r, *payload, pl_line, "boom.payload", "offset", cfg.boom.payload.offset_m, false)) {
    return false;
  }
  if (cfg.boom.payload.mass_kg < 0) {
    return r.fail(payload->get("mass"), "boom.payload.mass",
                  "must not be negative (got " + exact_text(cfg.boom.payload.mass_kg) + ")");
  }

  if (!read_truck(r, root, cfg.truck, cfg.stability)) return false;
  if (!read_control<N>(r, root, cfg)) return false;
  if (!read_sensors(r, root, cfg.tilt)) return false;

  // The core's own validation is the last word (it sees the merged model).
  Model<double, N> model;
  const ModelStatus st = build_model(cfg.boom, model);
  if (!st.ok()) {
    const std::string where = st.joint >= 0 ? "boom.joints[" + std::to_string(st.joint) + "]" : "boom";
    return r.fail(st.joint >= 0 ? toml_line(*(*joints)[static_cast<std::size_t>(st.joint)].as_table())
                                : boom_line,
                  where, to_string(st.error));
  }
  out = cfg;
  return true;
}

template <int N>
bool build_model_from(const MachineConfig<N>& cfg, Model<double, N>& model, ConfigError& err) {
  const ModelStatus st = build_model(cfg.boom, model);
  if (st.ok()) return true;
  err.file = cfg.path;
  err.line = 0;
  err.key_path = st.joint >= 0 ? "boom.joints[" + std::to_string(st.joint) + "]" : "boom";
  err.message = to_string(st.error);
  return false;
}

template bool load_machine<4>(const std::string&, MachineConfig<4>&, ConfigError&);
template bool load_machine<5>(const std::string&, MachineConfig<5>&, ConfigError&);
template bool build_model_from<4>(const MachineConfig<4>&, Model<double, 4>&, ConfigError&);
template bool build_model_from<5>(const MachineConfig<5>&, Model<double, 5>&, ConfigError&);

}  // namespace boomrt::config
