// boomrt envelope: the truck's safe working envelope, the stability margins as the
// turntable slews through a full turn at a given boom pose.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "boomrt/machine_file/tip_shape_config.hpp"
#include "boomrt/platform/shutdown_signal.hpp"
#include "boomrt/sim/gnuplot.hpp"
#include "gnuplot_figure.hpp"
#include "boomrt/sim/json_writer.hpp"
#include "boomrt/sim/truck_eval.hpp"
#include "boomrt/truck/stable_tip_shape.hpp"
#include "commands.hpp"
#include "common_options.hpp"
#include "finite_result.hpp"
#include "interrupted.hpp"
#include "joint_args.hpp"
#include "json_output.hpp"
#include "subcommand.hpp"

namespace boomrt::cli {
namespace {

const std::vector<OptionSpec> kOptions = {
    kConfigOption,
    {"q", true, "boom pose v1,...,vN, |q| <= 1e4; the turntable entry is swept (default: full reach, every\n"
                "                             revolute at the end of its range nearest zero, prismatic joints out)"},
    kPayloadOption,
    kSlopeRollOption,
    kSlopePitchOption,
    {"step-deg", true, "turntable step [deg] (default 5; 0.1 to 90)"},
    {"plot", true, "also draw the envelope as a polar plot into this PNG file (needs gnuplot)"},
    {"morph", false, "also the envelope with morphing: at each angle, the stability-optimal shape for the\n"
                     "                             same bucket tip and platform pitch (boomrt tip), 0.3 m clear of the ground"},
    kJsonOption,
    kAllowOutOfLimitsOption,
    kHelpOption,
};

void print_help() {
  std::printf(
      "usage: boomrt envelope [--config FILE] [--q POSE] [--payload KG] [--step-deg D]\n"
      "                       [--slope-roll RAD] [--slope-pitch RAD] [--plot FILE.png] [--morph] [--json]\n\n"
      "Sweeps the turntable from 0 to 360 degrees with the rest of the boom held at POSE and\n"
      "prints, per angle, the quasi-static stability measures of the truck: minimum wheel-load\n"
      "ratio, centre-of-pressure margin [m], force-angle measure [N rad], and whether the truck\n"
      "tips. The smallest margin over the turn is the envelope's limit at that pose.\n"
      "Exit status 2 on bad input.\n\noptions:\n%s",
      usage_lines(kOptions).c_str());
}

struct Row {
  double angle_deg;
  truck::TruckAssessment<double> a;
  // --morph: the stability-optimal shape for the same tip and platform pitch.
  bool morphed = false;
  double morph_min_load_ratio = 0, morph_cop_margin_m = 0;
};

// The polar plot: CoP margin and minimum wheel-load ratio against the turntable angle.
PlotOutcome plot_envelope(const std::string& png, const std::vector<Row>& rows, double payload_kg) {
  const bool morph = !rows.empty() && rows.front().morphed;
  const auto data = [&](std::ostream& d) {
    for (const Row& r : rows) {
      d << r.angle_deg << " " << r.a.stability.cop_margin_m << " " << r.a.stability.min_load_ratio << " "
        << r.morph_cop_margin_m << " " << r.morph_min_load_ratio << "\n";
    }
  };
  const auto script = [&](std::ostream& g, const std::string& data_path) {
    g << "set terminal pngcairo size 900,900 font 'sans,11'\n"
      << "set output " << gnuplot_quoted(png + ".tmp") << "\n"
      << "set title \"boomrt envelope, payload " << payload_kg
      << " kg: stability vs turntable angle\\n0 deg = boom forward over the cab, 90 deg = left side;"
         " 0 = tip-over\"\n"
      << "set polar\nset angles degrees\nset size square\nset grid polar 30\n"
      << "set theta counterclockwise top\nset rtics\nunset border\nunset xtics\nunset ytics\n"
      << "set key bottom right\n"
      << "plot " << gnuplot_quoted(data_path) << " using 1:($2 > 0 ? $2 : 0) with lines lw 2 title 'CoP margin [m]', "
      << "'' using 1:($3 > 0 ? $3 : 0) with lines lw 2 dt 2 title 'min wheel-load ratio'";
    if (morph) {
      g << ", '' using 1:($4 > 0 ? $4 : 0) with lines lw 2 title 'CoP margin, morphed [m]', "
        << "'' using 1:($5 > 0 ? $5 : 0) with lines lw 2 dt 2 title 'min wheel-load ratio, morphed'";
    }
    g << "\n";
  };
  return draw_gnuplot_figure("envelope", png, data, script);
}

// --morph: each row's tip (the pose at its turntable angle) and platform pitch, the
// stability-optimal shape for them from the pose. A tip no shape reaches within the
// limits and clear of the ground keeps the pose's own numbers (morphed false).
template <int N>
bool morph_rows(const LoadedMachine<N>& m, const truck::TruckModel<double>& tm, double roll, double pitch,
                VecN<double, N> q, std::vector<Row>& rows) {
  Data<double, N> data;
  const truck::TipShapeConfig<double> sc =
      config::tip_shape_config_from(m.config, tip_pose(m.model, data, q).platform_rad);
  truck::StableTipShape<double, N> search;
  const TipChainError e = search.configure(m.model, tm, m.config.stability, sc);
  if (e != TipChainError::kOk) {
    std::fprintf(stderr, "boomrt envelope: --morph: the boom has no tip-space inverse (%s)\n", to_string(e));
    return false;
  }
  const Vec3<double> gravity = truck::gravity_in_truck(tm.gravity_mps2, roll, pitch);
  for (Row& r : rows) {
    q[0] = r.angle_deg * M_PI / 180.0;
    const Vec3<double> tip = m.model.mount_position_m + m.model.R_mount * tip_pose(m.model, data, q).p0_m;
    r.morphed = search.solve(tip, gravity, q).verdict == truck::TipShapeVerdict::kOk;
    r.morph_min_load_ratio = r.morphed ? search.chosen().min_load_ratio : r.a.stability.min_load_ratio;
    r.morph_cop_margin_m = r.morphed ? search.chosen().cop_margin_m : r.a.stability.cop_margin_m;
  }
  return true;
}

struct RunEnvelope {
  const Args& args;
  std::string path;

  template <int N>
  int operator()() const {
    LoadedMachine<N> m;
    if (!load_with_payload<N>("envelope", args, path, m)) return kUsageExitCode;
    VecN<double, N> q;
    if (args.has("q")) {
      if (!read_joint_vector("envelope", args, "q", m, true, q)) return kUsageExitCode;
    } else {
      // Full reach: the prismatic joints out, every revolute at the end of its range
      // nearest zero (the booms as low as they go, the bucket in line with them).
      for (int i = 0; i < N; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const double lo = m.model.q_min[k], hi = m.model.q_max[k];
        q[i] = m.model.type[k] == JointType::kPrismatic ? hi : (std::fabs(lo) <= std::fabs(hi) ? lo : hi);
      }
    }
    double roll = 0, pitch = 0, step = 5;
    if (!read_slope("envelope", args, roll, pitch) ||
        !read_number("envelope", args, "step-deg", {0.1, 90, false, "a turntable step: --step-deg must be between 0.1 and 90 degrees"},
                     5.0, step) ||
        !check_joint_limits("envelope", args, m, q, 0)) {
      return kUsageExitCode;
    }
    truck::TruckModel<double> tm;
    if (!build_truck_model(m, tm)) return config::kConfigExitCode;
    Data<double, N> data;
    std::vector<Row> rows;
    const int steps = static_cast<int>(std::floor(360.0 / step + 1e-9));
    const VecN<double, N> zero = VecN<double, N>::Zero();
    for (int k = 0; k <= steps; ++k) {
      const double deg = std::fmin(k * step, 360.0);
      q[0] = deg * M_PI / 180.0;
      rows.push_back({deg, assess(m.model, data, tm, m.config.stability, q, zero, zero, roll, pitch)});
      if (!result_is_finite("envelope", finite(rows.back().a), "the stability at a turntable angle")) {
        return kUsageExitCode;
      }
    }
    if (args.has("morph") && !morph_rows(m, tm, roll, pitch, q, rows)) return kUsageExitCode;
    std::size_t worst = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (rows[i].a.stability.force_angle_Nrad < rows[worst].a.stability.force_angle_Nrad) worst = i;
    }
    if (const auto png = args.value("plot")) {
      // Ctrl-C while gnuplot draws: the plot is abandoned and the tool says so.
      if (!platform::install_shutdown_handlers()) {
        std::fprintf(stderr, "boomrt envelope: cannot install the SIGINT/SIGTERM handlers\n");
        return 1;
      }
      const PlotOutcome plotted = plot_envelope(*png, rows, m.config.boom.payload.mass_kg);
      if (plotted == PlotOutcome::kInterrupted) return interrupted_exit("envelope", " while plotting; no plot written");
      if (plotted == PlotOutcome::kFailed) return 1;
    }
    if (args.has("json")) {
      JsonWriter j;
      j.begin_object();
      write_inputs(j, path, "pose", q, m.config.boom.payload.mass_kg, roll, pitch);
      // One array per quantity, an entry per turntable angle.
      auto column = [&](const char* key, auto of_row) {
        j.key(key).begin_array();
        for (const Row& r : rows) j.value(of_row(r));
        j.end_array();
      };
      column("angles_deg", [](const Row& r) { return r.angle_deg; });
      column("min_load_ratio", [](const Row& r) { return r.a.stability.min_load_ratio; });
      column("cop_margin_m", [](const Row& r) { return r.a.stability.cop_margin_m; });
      column("force_angle", [](const Row& r) { return r.a.stability.force_angle_Nrad; });
      column("tip_over", [](const Row& r) { return r.a.stability.tip_over; });
      if (args.has("morph")) {
        column("morph_min_load_ratio", [](const Row& r) { return r.morph_min_load_ratio; });
        column("morph_cop_margin_m", [](const Row& r) { return r.morph_cop_margin_m; });
        column("morphed", [](const Row& r) { return r.morphed; });
      }
      j.key("worst_angle_deg").value(rows[worst].angle_deg);
      j.key("worst_force_angle").value(rows[worst].a.stability.force_angle_Nrad);
      j.key("worst_critical_edge").value(truck::edge_name(rows[worst].a.stability.critical_edge));
      j.end_object();
      return print_json("envelope", j);
    }
    std::printf("boomrt envelope: %s (payload %.1f kg, roll %.4f, pitch %.4f rad)\n", path.c_str(),
                m.config.boom.payload.mass_kg, roll, pitch);
    std::printf("  pose:");
    for (int i = 1; i < N; ++i) std::printf(" %s=%.4f", m.config.joint_names[static_cast<std::size_t>(i)].c_str(), q[i]);
    std::printf("\n\n  %9s %14s %14s %16s %8s %s\n", "turntable", "min load ratio", "CoP margin [m]",
                "force angle [Nrad]", "edge", "");
    for (const Row& r : rows) {
      const truck::Stability<double>& s = r.a.stability;
      std::printf("  %7.1f d %14.4f %14.4f %16.1f %8s %s\n", r.angle_deg, s.min_load_ratio, s.cop_margin_m,
                  s.force_angle_Nrad, truck::edge_name(s.critical_edge),
                  s.tip_over ? "TIPS" : (s.tip_over_imminent ? "imminent" : ""));
    }
    std::printf("\n  least stable at %.1f deg: force angle %.1f N rad about the %s edge%s\n", rows[worst].angle_deg,
                rows[worst].a.stability.force_angle_Nrad, truck::edge_name(rows[worst].a.stability.critical_edge),
                rows[worst].a.stability.tip_over ? " -- the truck TIPS there" : "");
    if (const auto png = args.value("plot")) std::printf("  plot: %s\n", png->c_str());
    return 0;
  }
};

}  // namespace

int cmd_envelope(int argc, char** argv) {
  return run_subcommand<RunEnvelope>("envelope", argc, argv, kOptions, print_help);
}

}  // namespace boomrt::cli
