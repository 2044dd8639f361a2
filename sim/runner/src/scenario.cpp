#include "boomrt/sim/scenario.hpp"

#include <array>
#include <cmath>
#include <cstdio>

namespace boomrt::cli {
namespace {

constexpr double kHalfPi = 1.5707963267948966;
// The tip scenarios' target: over the left side, level with the turntable's axis
// ([boom.mount] 1.2 m behind the sprung CG), 5 m out and 7 m up [m, truck axes].
constexpr std::array<double, 3> kSideTarget_m = {-1.2, 5.0, 7.0};
constexpr double kTipMoveTime_s = 6.0;

// The paper's four revolute joints (turntable, lower boom, upper boom, bucket) on
// `boom`: revolute joints take the values in order, prismatic joints are retracted.
template <int N>
std::vector<double> paper_pose(const Model<double, N>& boom, std::initializer_list<double> revolute) {
  std::vector<double> q(static_cast<std::size_t>(N), 0.0);
  auto it = revolute.begin();
  for (std::size_t i = 0; i < static_cast<std::size_t>(N); ++i) {
    if (boom.type[i] == JointType::kPrismatic) {
      q[i] = boom.q_min[i];
    } else if (it != revolute.end()) {
      q[i] = *it++;
    }
  }
  return q;
}

// The same pose with every prismatic joint at `fraction` of its stroke.
template <int N>
std::vector<double> with_extension(const Model<double, N>& boom, std::vector<double> q, double fraction) {
  for (std::size_t i = 0; i < static_cast<std::size_t>(N); ++i) {
    if (boom.type[i] == JointType::kPrismatic) q[i] = boom.q_min[i] + fraction * (boom.q_max[i] - boom.q_min[i]);
  }
  return q;
}

std::string joint_list(const std::vector<double>& q) {
  std::string s;
  for (double v : q) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%s%.6g", s.empty() ? "" : ", ", v);
    s += buf;
  }
  return "[" + s + "]";
}

}  // namespace

const char* to_string(SetPointKind k) {
  switch (k) {
    case SetPointKind::kJoints: return "joints";
    case SetPointKind::kTipStable: return "stable";
    case SetPointKind::kTipNearest: return "nearest";
    case SetPointKind::kRebalance: return "rebalance";
  }
  return "?";
}

const std::vector<std::string>& builtin_scenario_names() {
  static const std::vector<std::string> names = {"paper-sim1",        "paper-sim2",       "slew-to-side",
                                                 "tip-over-approach", "unknown-overload", "slope-5deg",
                                                 "tip-reach-side",    "tip-reach-side-nearest", "rebalance"};
  return names;
}

template <int N>
bool builtin_scenario(const std::string& name, const Model<double, N>& boom, Scenario& out, std::string& error) {
  out = Scenario{};
  out.name = name;
  // Truth (the plant's) is stated in every scenario: the payload, where it sits and
  // the ground's slope. The ECU is told none of it: it knows the machine file's
  // payload (boom.payload, the rated load in the shipped files) and measures the rest.
  const double rated_kg = boom.payload.mass_kg;
  out.payload_kg = rated_kg;
  out.payload_offset_m = std::array<double, 3>{boom.payload.offset_m.x(), boom.payload.offset_m.y(),
                                               boom.payload.offset_m.z()};
  out.slope_roll_rad = 0;
  out.slope_pitch_rad = 0;
  if (name == "paper-sim1") {
    // Paper, Simulation 1: the turntable slews from 0 to 60 degrees.
    out.description = "paper Simulation 1: turntable 0 -> 60 deg, lower boom at 15 deg, extension retracted";
    out.start_q = paper_pose(boom, {0.0, 0.261799, 0.0, 0.0});
    out.set_points.push_back({0.0, paper_pose(boom, {1.0472, 0.261799, 0.0, 0.0}), 0.0});
    out.duration_s = 8;
  } else if (name == "paper-sim2") {
    // Paper, Simulation 2: the upper boom rises from 0 to 30 degrees.
    out.description = "paper Simulation 2: upper boom 0 -> 30 deg with the turntable at 45 deg";
    out.start_q = paper_pose(boom, {0.785398, 0.261799, 0.0, 0.0});
    out.set_points.push_back({0.0, paper_pose(boom, {0.785398, 0.261799, 0.523599, 0.0}), 0.0});
    out.duration_s = 8;
  } else if (name == "slew-to-side") {
    // The rated platform load (the machine file's payload) at full extension,
    // slewed from over the cab to over the left side: the wheel loads move across.
    out.description = "rated payload, extension out: turntable 0 -> 90 deg (over the left side)";
    out.start_q = with_extension(boom, paper_pose(boom, {0.0, 0.3, 0.0, 0.0}), 1.0);
    out.set_points.push_back({0.5, with_extension(boom, paper_pose(boom, {kHalfPi, 0.3, 0.0, 0.0}), 1.0), 0.0});
    out.duration_s = 10;
  } else if (name == "tip-over-approach") {
    // 450 kg on the platform (2.8x rated) over the side; the operator lowers the
    // booms and runs the extension out, a pose whose centre-of-pressure margin is
    // under the envelope's limit: envelope protection must slow, then stop it.
    out.description =
        "450 kg over the left side, operator lowers both booms and extends: envelope protection must stop it";
    out.payload_kg = 450;
    out.start_q = paper_pose(boom, {kHalfPi, 0.6, 0.2, 0.0});
    out.set_points.push_back({0.5, with_extension(boom, paper_pose(boom, {kHalfPi, 0.0, 0.0, 0.0}), 1.0), 0.0});
    out.duration_s = 12;
  } else if (name == "unknown-overload") {
    // 2.8x the rated load in the platform; the ECU is told the rated load. The
    // operator waits 1 s (the platform was just loaded), then asks for the tip-over
    // approach. Weighed at rest, the overload refuses the margin-reducing move; with
    // [control.payload] estimate = false the ECU believes the rated load and lets the
    // boom go where the truck tips.
    out.description = "2.8x rated payload, ECU told the rated load; operator lowers the booms and extends";
    out.payload_kg = 2.8 * rated_kg;
    out.start_q = paper_pose(boom, {kHalfPi, 0.6, 0.2, 0.0});
    out.set_points.push_back({1.0, with_extension(boom, paper_pose(boom, {kHalfPi, 0.0, 0.0, 0.0}), 1.0), 0.0});
    out.duration_s = 12;
  } else if (name == "slope-5deg") {
    // On 5 degrees of roll with the left side low, the rated load at full extension
    // slews from over the cab to over the low side: the envelope must stop the slew
    // with its margin measured against the true attitude (the tilt sensor), where a
    // level-ground assumption would overstate it.
    out.description = "5 deg roll, left side low: rated payload, extension out, slewed over the low side";
    out.slope_roll_rad = -5.0 * kHalfPi / 90.0;
    out.start_q = with_extension(boom, paper_pose(boom, {0.0, 0.15, 0.0, 0.0}), 1.0);
    out.set_points.push_back({0.5, with_extension(boom, paper_pose(boom, {kHalfPi, 0.15, 0.0, 0.0}), 1.0), 0.0});
    out.duration_s = 12;
  } else if (name == "tip-reach-side" || name == "tip-reach-side-nearest" || name == "rebalance") {
    // The rated load, the boom raised over the cab with the extension out; the operator
    // asks for the bucket tip far over the left side (a target the level platform
    // reaches only with the lower boom high or the extension part way: the shape
    // matters). Stable: the ECU's search picks the shape the truck stands best under;
    // nearest: the shape nearest the start, what a tip controller without the search
    // takes. Rebalance: the nearest shape first, then the tip held while the telescope
    // moves to the family's best margin.
    const bool nearest = name != "tip-reach-side";
    const bool rebalance = name == "rebalance";
    out.description = rebalance
                          ? "rated payload: tip far over the left side with the nearest shape, then rebalanced in place"
                          : std::string("rated payload: the bucket tip from over the cab to far over the left side, ") +
                                (nearest ? "the shape nearest the start" : "the stability-optimal shape");
    // Rebalance starts retracted with the booms part way up: the nearest shape there
    // leaves the telescope room to move along the family with the tip held.
    out.start_q = rebalance ? paper_pose(boom, {0.0, 0.6, 0.5, -1.1})
                            : with_extension(boom, paper_pose(boom, {0.0, 0.3, 1.0, -1.3}), 1.0);
    out.set_points.push_back({0.5, {}, kTipMoveTime_s, nearest ? SetPointKind::kTipNearest : SetPointKind::kTipStable,
                              kSideTarget_m});
    out.duration_s = 14;
    if (rebalance) {
      // At 16 s, the boom settled on the nearest shape. With the computed-torque law:
      // under PD+gravity the static sag differs along the family, and the tip with it,
      // by up to 10 mm (docs/sim.md), twice the 5 mm the rebalance holds it to.
      out.set_points.push_back({16.0, {}, kTipMoveTime_s, SetPointKind::kRebalance, {}});
      out.duration_s = 26;
      out.controller = std::string("computed-torque");
    }
  } else {
    std::string list;
    for (const std::string& n : builtin_scenario_names()) list += (list.empty() ? "" : ", ") + n;
    error = "unknown scenario '" + name + "' (built in: " + list + "; or a .toml scenario file)";
    return false;
  }
  return true;
}

template <int N>
bool check_scenario(const Scenario& s, const Model<double, N>& boom, std::string& error) {
  auto check_pose = [&](const std::vector<double>& q, const std::string& what) {
    if (q.size() != static_cast<std::size_t>(N)) {
      error = "scenario '" + s.name + "': " + what + " has " + std::to_string(q.size()) +
              " entries; the machine has " + std::to_string(N) + " joints";
      return false;
    }
    for (std::size_t i = 0; i < q.size(); ++i) {
      if (!std::isfinite(q[i]) || q[i] < boom.q_min[i] || q[i] > boom.q_max[i]) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "entry %zu = %.17g is outside the joint's limits [%.17g, %.17g]", i + 1,
                      q[i], boom.q_min[i], boom.q_max[i]);
        error = "scenario '" + s.name + "': " + what + " " + joint_list(q) + ": " + buf;
        return false;
      }
    }
    return true;
  };
  if (!(s.duration_s > 0) || !std::isfinite(s.duration_s) || s.duration_s > 3600) {
    error = "scenario '" + s.name + "': duration must be in (0, 3600] s";
    return false;
  }
  if (!check_pose(s.start_q, "start")) return false;
  double last = 0;
  for (std::size_t k = 0; k < s.set_points.size(); ++k) {
    const ScenarioSetPoint& p = s.set_points[k];
    const std::string what = "set point " + std::to_string(k + 1);
    if (p.kind == SetPointKind::kJoints && !check_pose(p.q, what)) return false;
    for (const double c : p.tip_m) {
      if (!std::isfinite(c) || std::fabs(c) > kMaxTipCoordinate_m) {
        error = "scenario '" + s.name + "': " + what + ": tip coordinates must be finite and within +-83.886 m";
        return false;
      }
    }
    if (!(p.time_s >= last) || !std::isfinite(p.time_s)) {
      error = "scenario '" + s.name + "': " + what + ": times must be finite and in order";
      return false;
    }
    if (!(p.move_time_s >= 0) || !std::isfinite(p.move_time_s) || (p.is_tip() && p.move_time_s > kMaxTipMoveTime_s)) {
      error = "scenario '" + s.name + "': " + what + ": move_time must be finite and >= 0 (a tip set point's <= 65.535 s)";
      return false;
    }
    last = p.time_s;
  }
  if (s.payload_kg && (!(*s.payload_kg >= 0) || !std::isfinite(*s.payload_kg))) {
    error = "scenario '" + s.name + "': payload must be a finite, non-negative mass";
    return false;
  }
  return true;
}

template bool builtin_scenario<4>(const std::string&, const Model<double, 4>&, Scenario&, std::string&);
template bool builtin_scenario<5>(const std::string&, const Model<double, 5>&, Scenario&, std::string&);
template bool check_scenario<4>(const Scenario&, const Model<double, 4>&, std::string&);
template bool check_scenario<5>(const Scenario&, const Model<double, 5>&, std::string&);

}  // namespace boomrt::cli
