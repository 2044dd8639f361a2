// boomrt tip: the boom shape for a bucket-tip target that the truck stands best under,
// beside the shape a tip controller without the search would give.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "boomrt/machine_file/tip_shape_config.hpp"
#include "boomrt/sim/json_writer.hpp"
#include "boomrt/sim/truck_eval.hpp"
#include "boomrt/truck/stable_tip_shape.hpp"
#include "commands.hpp"
#include "common_options.hpp"
#include "joint_args.hpp"
#include "json_output.hpp"
#include "subcommand.hpp"
#include "interrupted.hpp"
#include "tip_grid.hpp"
#include "tip_grid_plot.hpp"

namespace boomrt::cli {
namespace {

const std::vector<OptionSpec> kOptions = {
    kConfigOption,
    {"tip", true, "target x,y,z of the bucket tip [m], truck axes (ISO 8855: x forward, y left, z up,\n"
                  "                             origin at the sprung CG), |x|, |y|, |z| <= 100 (required unless --grid)"},
    kPayloadOption,
    kSlopeRollOption,
    kSlopePitchOption,
    {"from", true, "the boom's present joint positions, for the naive shape (default: all zero, within limits)"},
    {"platform", true, "platform pitch to hold [rad], |pitch| <= pi/2 (default 0: level)"},
    {"clearance", true, "lowest point of the boom's centre line above the ground [m], 0 to 10 (default 0.3)"},
    {"grid", false, "instead of one target: a polar grid of targets over the work envelope (12 headings,\n"
                    "                             reaches 2..10 m from the turntable axis and heights 2.5..10 m above the\n"
                    "                             ground every 0.5 m), each from the stowed boom; prints what morphing gains"},
    {"plot", true, "with --grid: also draw the minimum wheel-load ratio gained over the envelope as a polar\n"
                   "                             plot into this PNG file (needs gnuplot)"},
    kJsonOption,
    kHelpOption,
};

void print_help() {
  std::printf(
      "usage: boomrt tip [--config FILE] --tip x,y,z [--payload KG] [--slope-roll RAD]\n"
      "                  [--slope-pitch RAD] [--from q1,...,qN] [--platform RAD] [--clearance M] [--json]\n"
      "       boomrt tip [--config FILE] --grid [--payload KG] [--slope-roll RAD] [--slope-pitch RAD]\n"
      "                  [--plot FILE.png] [--json]\n\n"
      "With the platform held level the boom is redundant for its tip: the telescope's extension\n"
      "and the turntable and elbow branches are free. This searches a fixed set of shapes that\n"
      "put the tip on the target within the joint limits and clear of the ground, and picks the\n"
      "one with the largest minimum wheel-load ratio among those whose centre-of-pressure margin\n"
      "is above the envelope's warning level (all of them when none is). It prints that shape\n"
      "and the naive one: the feasible shape nearest the present joints (--from).\n"
      "Exit status 2 on bad input and for a target no shape reaches (with the reason).\n\noptions:\n%s",
      usage_lines(kOptions).c_str());
}

template <int N>
void write_shape(JsonWriter& j, const truck::TipShape<double, N>& s) {
  j.key("q").numbers(s.q);
  j.key("tip").numbers(s.tip_truck_m);
  j.key("extension_m").value(s.extension_m);
  j.key("turntable").value(s.turntable == TurntableBranch::kFront ? "front" : "back");
  j.key("elbow").value(s.elbow == ElbowBranch::kUp ? "up" : "down");
  j.key("min_load_ratio").value(s.min_load_ratio);
  j.key("cop_margin_m").value(s.cop_margin_m);
  j.key("lowest_point_m").value(s.clearance_m);
  j.key("tip_over").value(s.tips_over);
}

template <int N>
void print_shape(const char* what, const LoadedMachine<N>& m, const truck::TipShape<double, N>& s) {
  std::printf("  %s: %s turntable, elbow %s, extension %.3f m\n", what,
              s.turntable == TurntableBranch::kFront ? "front" : "back", s.elbow == ElbowBranch::kUp ? "up" : "down",
              s.extension_m);
  for (int i = 0; i < N; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const bool prismatic = m.model.type[k] == JointType::kPrismatic;
    std::printf("    %-12s %10.4f %s\n", m.config.joint_names[k].c_str(), prismatic ? s.q[i] : s.q[i] * 180.0 / M_PI,
                prismatic ? "m" : "deg");
  }
  std::printf("    min load ratio %.4f, CoP margin %.4f m, lowest point %.3f m above the ground%s\n\n",
              s.min_load_ratio, s.cop_margin_m, s.clearance_m, s.tips_over ? ", TIPS OVER" : "");
}

struct RunTip {
  const Args& args;
  std::string path;

  template <int N>
  int report_grid(const LoadedMachine<N>& m, truck::StableTipShape<double, N>& search, const Vec3<double>& gravity,
                  const VecN<double, N>& stowed, double warning_m, double roll, double pitch) const {
    const std::vector<TipGridPoint> points = run_tip_grid(search, m.model, gravity, stowed, TipGridSpec{});
    const double limit_m = m.config.control.executive.envelope.limit_margin;
    const TipGridSummary s = summarise_tip_grid(points, warning_m, limit_m);
    if (const auto png = args.value("plot")) {
      if (!platform::install_shutdown_handlers()) {
        std::fprintf(stderr, "boomrt tip: cannot install the SIGINT/SIGTERM handlers\n");
        return 1;
      }
      char title[160];
      std::snprintf(title, sizeof title,
                    "boomrt tip --grid, payload %.1f kg, slope roll %.3f / pitch %.3f rad: min wheel-load ratio gained",
                    m.config.boom.payload.mass_kg, roll, pitch);
      const PlotOutcome plotted = plot_tip_grid(
          *png, points, title, "seen from above: 0 deg = forward over the cab, 90 deg = left side; radius = reach [m]");
      if (plotted == PlotOutcome::kInterrupted) return interrupted_exit("tip", " while plotting; no plot written");
      if (plotted == PlotOutcome::kFailed) return 1;
    }
    if (args.has("json")) {
      JsonWriter j;
      j.begin_object();
      j.key("config").value(path);
      j.key("payload_kg").value(m.config.boom.payload.mass_kg);
      j.key("targets").value(s.targets);
      j.key("reachable").value(s.reachable);
      j.key("min_load_ratio_gain").begin_object();
      j.key("median").value(s.ratio_gain_median).key("worst").value(s.ratio_gain_worst).key("best").value(s.ratio_gain_best);
      j.end_object();
      j.key("cop_margin_gain_m").begin_object();
      j.key("median").value(s.cop_gain_median_m).key("worst").value(s.cop_gain_worst_m).key("best").value(s.cop_gain_best_m);
      j.end_object();
      j.key("naive_at_limit").value(s.naive_at_limit);
      j.key("reached_only_by_morphing").value(s.reached_only_by_morphing);
      j.key("naive_below_warning").value(s.naive_below_warning);
      j.key("chosen_above_warning_of_those").value(s.chosen_above_warning_of_those);
      j.end_object();
      return print_json("tip", j);
    }
    std::printf("boomrt tip --grid: %s (payload %.1f kg)\n", path.c_str(), m.config.boom.payload.mass_kg);
    std::printf("  %d targets, %d reachable with a level platform\n", s.targets, s.reachable);
    std::printf("  min load ratio gained:  median %+.4f, worst %+.4f, best %+.4f\n", s.ratio_gain_median,
                s.ratio_gain_worst, s.ratio_gain_best);
    std::printf("  CoP margin gained [m]:  median %+.4f, worst %+.4f, best %+.4f\n", s.cop_gain_median_m,
                s.cop_gain_worst_m, s.cop_gain_best_m);
    std::printf("  naive shape at or below the envelope's limit (%.2f m): %d, of which reached by morphing: %d\n",
                limit_m, s.naive_at_limit, s.reached_only_by_morphing);
    std::printf("  naive shape below the warning level (%.2f m): %d, of which above it by morphing: %d\n", warning_m,
                s.naive_below_warning, s.chosen_above_warning_of_those);
    return 0;
  }

  template <int N>
  int operator()() const {
    LoadedMachine<N> m;
    if (!load_with_payload<N>("tip", args, path, m)) return kUsageExitCode;
    std::vector<double> tip(3, 0.0);
    std::string error;
    const auto tip_text = args.value("tip");
    const bool grid = args.has("grid");
    if (grid == bool(tip_text)) {
      std::fprintf(stderr, "boomrt tip: %s (see --help)\n",
                   grid ? "--grid and --tip exclude each other" : "--tip is required");
      return kUsageExitCode;
    }
    if (!grid && args.has("plot")) {
      std::fprintf(stderr, "boomrt tip: --plot draws the --grid results (see --help)\n");
      return kUsageExitCode;
    }
    if (!grid && !parse_number_list("tip", *tip_text, 3, tip, error)) {
      std::fprintf(stderr, "boomrt tip: %s\n", error.c_str());
      return kUsageExitCode;
    }
    for (std::size_t i = 0; i < tip.size(); ++i) {
      if (std::fabs(tip[i]) > 100.0) {
        std::fprintf(stderr, "boomrt tip: --tip entry %zu = %.17g is outside [-100, 100] m\n", i + 1, tip[i]);
        return kUsageExitCode;
      }
    }
    double roll = 0, pitch = 0, platform = 0, clearance = 0.3;
    VecN<double, N> from;
    if (!read_slope("tip", args, roll, pitch) ||
        !read_number("tip", args, "platform", {-M_PI / 2, M_PI / 2, false, "a pitch in [-pi/2, pi/2] rad"}, 0.0,
                     platform) ||
        !read_number("tip", args, "clearance", {0.0, 10.0, false, "a height in [0, 10] m"}, 0.3, clearance) ||
        !read_joint_vector("tip", args, "from", m, false, from)) {
      return kUsageExitCode;
    }
    for (int i = 0; i < N; ++i) {
      const auto k = static_cast<std::size_t>(i);
      if (!args.has("from")) from[i] = std::fmin(std::fmax(0.0, m.model.q_min[k]), m.model.q_max[k]);
    }
    truck::TruckModel<double> tm;
    if (!build_truck_model(m, tm)) return config::kConfigExitCode;
    const truck::TipShapeConfig<double> sc = config::tip_shape_config_from(m.config, platform, clearance);
    truck::StableTipShape<double, N> search;
    const TipChainError ce = search.configure(m.model, tm, m.config.stability, sc);
    if (ce != TipChainError::kOk) {
      std::fprintf(stderr, "boomrt tip: %s: the boom has no tip-space inverse (%s)\n", path.c_str(), to_string(ce));
      return kUsageExitCode;
    }
    const Vec3<double> gravity = truck::gravity_in_truck(tm.gravity_mps2, roll, pitch);
    if (grid) return report_grid(m, search, gravity, from, sc.warning_margin_m, roll, pitch);
    const Vec3<double> target(tip[0], tip[1], tip[2]);
    const auto& r = search.solve(target, gravity, from);
    if (r.verdict != truck::TipShapeVerdict::kOk) {
      std::fprintf(stderr, "boomrt tip: --tip %s: %s (%d shapes tried, platform %.4f rad, clearance %.2f m)\n",
                   tip_text->c_str(), truck::to_string(r.verdict), r.candidates, platform, clearance);
      return kUsageExitCode;
    }
    const truck::TipShape<double, N>& best = search.chosen();
    const truck::TipShape<double, N>& naive = search.naive();
    const double limit = m.config.control.executive.envelope.limit_margin;
    if (args.has("json")) {
      JsonWriter j;
      j.begin_object();
      write_inputs(j, path, "target", target, m.config.boom.payload.mass_kg, roll, pitch);
      j.key("platform_rad").value(platform);
      j.key("min_clearance_m").value(clearance);
      write_shape(j, best);
      j.key("meets_warning").value(r.chosen_meets_warning);
      j.key("warning_margin_m").value(sc.warning_margin_m);
      j.key("limit_margin_m").value(limit);
      j.key("naive").begin_object();
      write_shape(j, naive);
      j.end_object();
      j.key("candidates").value(r.candidates);
      j.key("feasible").value(r.feasible);
      j.end_object();
      return print_json("tip", j);
    }
    std::printf("boomrt tip: %s, target (%.3f, %.3f, %.3f) m (payload %.1f kg, roll %.4f rad, pitch %.4f rad)\n",
                path.c_str(), target.x(), target.y(), target.z(), m.config.boom.payload.mass_kg, roll, pitch);
    std::printf("  %d of %d shapes reach it level within the limits and %.2f m clear of the ground\n\n", r.feasible,
                r.candidates, clearance);
    print_shape("chosen", m, best);
    print_shape("naive (nearest the present joints)", m, naive);
    std::printf("  gained: min load ratio %+.4f, CoP margin %+.4f m%s\n", best.min_load_ratio - naive.min_load_ratio,
                best.cop_margin_m - naive.cop_margin_m,
                r.chosen_meets_warning ? "" : " (no shape keeps the CoP margin above the warning level)");
    return 0;
  }
};

}  // namespace

int cmd_tip(int argc, char** argv) { return run_subcommand<RunTip>("tip", argc, argv, kOptions, print_help); }

}  // namespace boomrt::cli
