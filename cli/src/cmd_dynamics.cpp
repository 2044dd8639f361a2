// boomrt dynamics: joint forces and the boom's wrenches on the truck for one state.
#include <cstdio>
#include <string>
#include <vector>

#include "boomrt/dynamics/boom.hpp"
#include "boomrt/sim/json_writer.hpp"
#include "commands.hpp"
#include "common_options.hpp"
#include "finite_result.hpp"
#include "joint_args.hpp"
#include "json_output.hpp"
#include "subcommand.hpp"

namespace boomrt::cli {
namespace {

const std::vector<OptionSpec> kOptions = joint_state_options({});

void print_help() {
  std::printf(
      "usage: boomrt dynamics [--config FILE] --q v1,...,vN [--qd ...] [--qdd ...] [--json]\n\n"
      "Inverse dynamics of the boom by recursive Newton-Euler (fixed base, gravity along\n"
      "-z0): the joint forces for (q, qd, qdd), the wrench the boom exerts on the truck at\n"
      "its mount (frame 0 axes, about frame 0's origin) and at the truck's sprung CG (truck\n"
      "axes, ISO 8855). SI units. Exit status 2 on bad input.\n\noptions:\n%s",
      usage_lines(kOptions).c_str());
}

const char* unit_of(JointType t) { return t == JointType::kRevolute ? "N m" : "N"; }

struct RunDynamics {
  const Args& args;
  std::string path;

  template <int N>
  int operator()() const {
    LoadedMachine<N> m;
    if (!load_machine<N>(path, m)) return config::kConfigExitCode;
    VecN<double, N> q, qd, qdd;
    if (!read_joint_vector("dynamics", args, "q", m, true, q) ||
        !read_joint_vector("dynamics", args, "qd", m, false, qd) ||
        !read_joint_vector("dynamics", args, "qdd", m, false, qdd) || !check_joint_limits("dynamics", args, m, q)) {
      return kUsageExitCode;
    }

    Data<double, N> data;
    const VecN<double, N> tau = rnea(m.model, data, q, qd, qdd);
    const Wrench<double> mount = mount_wrench(data);
    const Wrench<double> cg = cg_wrench(m.model, mount);
    if (!result_is_finite("dynamics", tau.allFinite() && finite(mount) && finite(cg), "the joint force or wrench")) {
      return kUsageExitCode;
    }

    if (args.has("json")) {
      JsonWriter j;
      j.begin_object();
      j.key("config").value(path);
      j.key("joints").value(N);
      j.key("joint_names").begin_array();
      for (const auto& n : m.config.joint_names) j.value(n);
      j.end_array();
      j.key("q").numbers(q);
      j.key("qd").numbers(qd);
      j.key("qdd").numbers(qdd);
      j.key("tau").numbers(tau);
      j.key("mount_wrench").begin_object();
      j.key("force").numbers(mount.force_N).key("moment").numbers(mount.moment_Nm);
      j.end_object();
      j.key("cg_wrench").begin_object();
      j.key("force").numbers(cg.force_N).key("moment").numbers(cg.moment_Nm);
      j.end_object();
      j.end_object();
      return print_json("dynamics", j);
    }
    std::printf("boomrt dynamics: %s (%d joints, payload %.1f kg)\n\n", path.c_str(), N,
                m.config.boom.payload.mass_kg);
    std::printf("  %-12s %-9s %14s %14s %14s %16s\n", "joint", "type", "q", "qd", "qdd", "tau");
    for (int i = 0; i < N; ++i) {
      const auto k = static_cast<std::size_t>(i);
      std::printf("  %-12s %-9s %14.6f %14.6f %14.6f %12.3f %-3s\n", m.config.joint_names[k].c_str(),
                  m.model.type[k] == JointType::kRevolute ? "revolute" : "prismatic", q[i], qd[i],
                  qdd[i], tau[i], unit_of(m.model.type[k]));
    }
    std::printf("\n  mount wrench (boom on truck, frame 0 axes, about frame 0's origin)\n");
    std::printf("    force  [N]   %14.3f %14.3f %14.3f\n", mount.force_N.x(), mount.force_N.y(),
                mount.force_N.z());
    std::printf("    moment [N m] %14.3f %14.3f %14.3f\n", mount.moment_Nm.x(), mount.moment_Nm.y(),
                mount.moment_Nm.z());
    std::printf("  CG wrench (boom on truck, truck axes x fwd y left z up, about the sprung CG)\n");
    std::printf("    force  [N]   %14.3f %14.3f %14.3f\n", cg.force_N.x(), cg.force_N.y(), cg.force_N.z());
    std::printf("    moment [N m] %14.3f %14.3f %14.3f\n", cg.moment_Nm.x(), cg.moment_Nm.y(),
                cg.moment_Nm.z());
    return 0;
  }
};

}  // namespace

int cmd_dynamics(int argc, char** argv) {
  return run_subcommand<RunDynamics>("dynamics", argc, argv, kOptions, print_help, {"q"});
}

}  // namespace boomrt::cli
