#pragma once
// Reading a machine's inputs from the command line (--q, --qd, --qdd, --payload,
// the slope) within the bounds of input_limits.hpp and checking the pose against
// the joint limits, shared by the subcommands.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "boomrt/machine_file/machine_config.hpp"
#include "boomrt/sim/machine_loader.hpp"
#include "cli_args.hpp"
#include "input_limits.hpp"

namespace boomrt::cli {

// Fills v from option `name` (all zeros when absent and not required). Prints the
// error and returns false on bad input.
template <int N>
bool read_joint_vector(const char* command, const Args& args, const char* name, const LoadedMachine<N>& m,
                       bool required, VecN<double, N>& v) {
  v.setZero();
  const auto text = args.value(name);
  if (!text) {
    if (required) std::fprintf(stderr, "boomrt %s: --%s is required (see --help)\n", command, name);
    return !required;
  }
  std::vector<double> values;
  std::string error;
  if (!parse_number_list(name, *text, N, values, error)) {
    std::fprintf(stderr, "boomrt %s: %s (the machine in %s has %d joints)\n", command, error.c_str(),
                 m.config.path.c_str(), N);
    return false;
  }
  const double bound = joint_vector_bound(name);
  for (int i = 0; i < N; ++i) {
    v[i] = values[static_cast<std::size_t>(i)];
    if (std::fabs(v[i]) > bound) {
      std::fprintf(stderr, "boomrt %s: --%s entry %d = %.17g is outside [-%g, %g], the range the models compute\n",
                   command, name, i + 1, v[i], bound, bound);
      return false;
    }
  }
  return true;
}

// Joint positions outside their limits: an error, or a warning with --allow-out-of-limits.
// `skip` names a joint the caller sets itself (-1: none).
template <int N>
bool check_joint_limits(const char* command, const Args& args, const LoadedMachine<N>& m,
                        const VecN<double, N>& q, int skip = -1) {
  bool out = false;
  const bool allowed = args.has("allow-out-of-limits");
  for (int i = 0; i < N; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (i == skip || (q[i] >= m.model.q_min[k] && q[i] <= m.model.q_max[k])) continue;
    out = true;
    std::fprintf(stderr, "boomrt %s: %s: --q entry %d (%s) = %.17g is outside its limits [%.17g, %.17g]\n",
                 command, allowed ? "warning" : "error", i + 1, m.config.joint_names[k].c_str(), q[i],
                 m.model.q_min[k], m.model.q_max[k]);
  }
  if (out && !allowed) {
    std::fprintf(stderr, "boomrt %s: pass --allow-out-of-limits to evaluate anyway\n", command);
    return false;
  }
  return true;
}

inline const NumberRange kFiniteNumber{-1.7976931348623157e308, 1.7976931348623157e308, false, "a finite number"};

// Number option `name` in `range`, or `fallback` when absent.
inline bool read_number(const char* command, const Args& args, const char* name, const NumberRange& range,
                        double fallback, double& out) {
  out = fallback;
  std::string error;
  if (tool_options::read_double(args, name, range, out, error)) return true;
  std::fprintf(stderr, "boomrt %s: %s\n", command, error.c_str());
  return false;
}

// --slope-roll and --slope-pitch [rad], 0 when absent.
inline bool read_slope(const char* command, const Args& args, double& roll, double& pitch) {
  const NumberRange slope{-kMaxSlopeRad, kMaxSlopeRad, false, "a slope in [-pi/2, pi/2] rad"};
  return read_number(command, args, "slope-roll", slope, 0.0, roll) &&
         read_number(command, args, "slope-pitch", slope, 0.0, pitch);
}

// Loads the machine and applies --payload: the shared front half of loads and envelope.
template <int N>
bool load_with_payload(const char* command, const Args& args, const std::string& path, LoadedMachine<N>& m) {
  if (!load_machine<N>(path, m)) return false;
  if (!args.has("payload")) return true;
  double kg = 0;
  if (!read_number(command, args, "payload", {0, kMaxPayloadKg, false, "a mass in kg in [0, 1e5]"}, 0.0, kg)) {
    return false;
  }
  m.config.boom.payload.mass_kg = kg;
  config::ConfigError err;
  if (!config::build_model_from<N>(m.config, m.model, err)) {
    std::fprintf(stderr, "boomrt %s: %s\n", command, err.to_string().c_str());
    return false;
  }
  return true;
}

}  // namespace boomrt::cli
