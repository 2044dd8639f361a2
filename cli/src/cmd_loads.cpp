// boomrt loads: the truck's quasi-static wheel loads and stability under the boom.
#include <cstdio>
#include <string>
#include <vector>

#include "boomrt/sim/json_writer.hpp"
#include "boomrt/sim/truck_eval.hpp"
#include "commands.hpp"
#include "common_options.hpp"
#include "finite_result.hpp"
#include "joint_args.hpp"
#include "json_output.hpp"
#include "subcommand.hpp"

namespace boomrt::cli {
namespace {

const std::vector<OptionSpec> kOptions = joint_state_options({kPayloadOption, kSlopeRollOption, kSlopePitchOption});

void print_help() {
  std::printf(
      "usage: boomrt loads [--config FILE] --q v1,...,vN [--qd ...] [--qdd ...] [--payload KG]\n"
      "                    [--slope-roll RAD] [--slope-pitch RAD] [--json]\n\n"
      "The four wheel normal loads the truck settles to under the boom (the quasi-static\n"
      "equilibrium of the 7-DOF model, with the boom's wrench for the truck's slope), the\n"
      "lifted wheels, the centre of pressure and the three stability measures: minimum\n"
      "load ratio, centre-of-pressure margin to the wheel polygon, force-angle measure.\n"
      "Exit status 2 on bad input.\n\noptions:\n%s",
      usage_lines(kOptions).c_str());
}

struct RunLoads {
  const Args& args;
  std::string path;

  template <int N>
  int operator()() const {
    LoadedMachine<N> m;
    if (!load_with_payload<N>("loads", args, path, m)) return kUsageExitCode;
    VecN<double, N> q, qd, qdd;
    double roll = 0, pitch = 0;
    if (!read_joint_vector("loads", args, "q", m, true, q) || !read_joint_vector("loads", args, "qd", m, false, qd) ||
        !read_joint_vector("loads", args, "qdd", m, false, qdd) ||
        !read_slope("loads", args, roll, pitch) || !check_joint_limits("loads", args, m, q)) {
      return kUsageExitCode;
    }
    truck::TruckModel<double> tm;
    if (!build_truck_model(m, tm)) return config::kConfigExitCode;
    Data<double, N> data;
    const truck::TruckAssessment<double> a = assess(m.model, data, tm, m.config.stability, q, qd, qdd, roll, pitch);
    if (!result_is_finite("loads", finite(a), "the wheel loads or stability")) return kUsageExitCode;
    if (args.has("json")) {
      JsonWriter j;
      j.begin_object();
      write_inputs(j, path, "q", q, m.config.boom.payload.mass_kg, roll, pitch);
      write_assessment(j, a);
      j.end_object();
      return print_json("loads", j);
    }
    const truck::Stability<double>& s = a.stability;
    std::printf("boomrt loads: %s (payload %.1f kg, roll %.4f rad, pitch %.4f rad)\n\n", path.c_str(),
                m.config.boom.payload.mass_kg, roll, pitch);
    if (a.status != truck::QuasiStaticStatus::kOk) {
      std::printf("  NO EQUILIBRIUM: %s -- the truck tips over; the loads below balance nothing\n\n",
                  truck::quasi_static_status_name(a.status));
    }
    std::printf("  wheel loads [N]   front left %10.1f%s   front right %10.1f%s\n", a.loads.load_N[0],
                a.loads.lifted[0] ? " LIFTED" : "", a.loads.load_N[1], a.loads.lifted[1] ? " LIFTED" : "");
    std::printf("                    rear left  %10.1f%s   rear right  %10.1f%s\n", a.loads.load_N[2],
                a.loads.lifted[2] ? " LIFTED" : "", a.loads.load_N[3], a.loads.lifted[3] ? " LIFTED" : "");
    std::printf("  total %.1f N on %d wheels\n\n", a.loads.total_N, int(a.contacts));
    std::printf("  CG wrench force  [N]   %12.3f %12.3f %12.3f\n", a.cg_wrench.force_N.x(), a.cg_wrench.force_N.y(),
                a.cg_wrench.force_N.z());
    std::printf("            moment [N m] %12.3f %12.3f %12.3f\n\n", a.cg_wrench.moment_Nm.x(),
                a.cg_wrench.moment_Nm.y(), a.cg_wrench.moment_Nm.z());
    std::printf("  min load ratio    %.4f (%s wheel)\n", s.min_load_ratio, truck::corner_name(s.min_load_corner));
    std::printf("  centre of pressure (%.4f, %.4f) m, %.4f m inside the %s edge\n", s.cop_x_m, s.cop_y_m,
                s.cop_margin_m, truck::edge_name(s.cop_edge));
    std::printf("  force angle       %.1f N rad (%.4f rad, critical edge: %s)\n", s.force_angle_Nrad,
                s.force_angle_rad, truck::edge_name(s.critical_edge));
    std::printf("  tip-over %s%s\n", s.tip_over ? "YES" : "no", s.tip_over_imminent ? ", IMMINENT (below a threshold)" : "");
    return 0;
  }
};

}  // namespace

int cmd_loads(int argc, char** argv) { return run_subcommand<RunLoads>("loads", argc, argv, kOptions, print_help); }

}  // namespace boomrt::cli
