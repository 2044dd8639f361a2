// boomrt envelope: the truck's safe working envelope, the stability margins as the
// turntable slews through a full turn at a given boom pose.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "boomrt/sim/json_writer.hpp"
#include "boomrt/sim/machine_loader.hpp"
#include "boomrt/sim/truck_eval.hpp"
#include "cli_args.hpp"
#include "commands.hpp"
#include "joint_args.hpp"
#include "machine_file_arg.hpp"

namespace boomrt::cli {
namespace {

const std::vector<OptionSpec> kOptions = {
    {"config", true, kConfigOptionHelp},
    {"q", true, "boom pose v1,...,vN; the turntable entry is swept (default: every joint at its\n"
                "                             lower limit except the prismatic ones at their upper limit: full reach)"},
    {"payload", true, "platform payload [kg] instead of the file's [boom.payload] mass"},
    {"slope-roll", true, "truck roll [rad] (default 0)"},
    {"slope-pitch", true, "truck pitch [rad] (default 0)"},
    {"step-deg", true, "turntable step [deg] (default 5; 0.1 to 90)"},
    {"plot", true, "also draw the envelope as a polar plot into this PNG file (needs gnuplot)"},
    {"json", false, "print one JSON object instead of a table"},
    {"allow-out-of-limits", false, "warn instead of failing when q is outside the joint limits"},
    {"help", false, "show this help"},
};

void print_help() {
  std::printf(
      "usage: boomrt envelope [--config FILE] [--q POSE] [--payload KG] [--step-deg D]\n"
      "                       [--slope-roll RAD] [--slope-pitch RAD] [--plot FILE.png] [--json]\n\n"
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
};

// Writes the polar plot with gnuplot: the data and the script go to temporary files,
// the PNG to FILE.tmp, renamed into place only when gnuplot succeeded.
bool plot_envelope(const std::string& png, const std::vector<Row>& rows, double payload_kg) {
  char dir_template[] = "/tmp/boomrt-envelope-XXXXXX";
  const char* dir = mkdtemp(dir_template);
  if (dir == nullptr) {
    std::fprintf(stderr, "boomrt envelope: cannot create a temporary folder for the plot\n");
    return false;
  }
  const std::string data = std::string(dir) + "/envelope.dat";
  const std::string script = std::string(dir) + "/envelope.gp";
  {
    std::ofstream d(data);
    for (const Row& r : rows) {
      d << r.angle_deg << " " << r.a.stability.cop_margin_m << " " << r.a.stability.min_load_ratio << "\n";
    }
  }
  const std::string tmp = png + ".tmp";
  {
    std::ofstream g(script);
    g << "set terminal pngcairo size 900,900 font 'sans,11'\n"
      << "set output '" << tmp << "'\n"
      << "set title \"boomrt envelope, payload " << payload_kg
      << " kg: stability vs turntable angle\\n0 deg = boom forward over the cab, 90 deg = left side;"
         " 0 = tip-over\"\n"
      << "set polar\nset angles degrees\nset size square\nset grid polar 30\n"
      << "set theta counterclockwise top\nset rtics\nunset border\nunset xtics\nunset ytics\n"
      << "set key bottom right\n"
      << "plot '" << data << "' using 1:($2 > 0 ? $2 : 0) with lines lw 2 title 'CoP margin [m]', "
      << "'' using 1:($3 > 0 ? $3 : 0) with lines lw 2 dt 2 title 'min wheel-load ratio'\n";
  }
  const std::string cmd = "gnuplot '" + script + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  std::remove(data.c_str());
  std::remove(script.c_str());
  rmdir(dir);
  if (rc != 0) {
    std::remove(tmp.c_str());
    std::fprintf(stderr, "boomrt envelope: gnuplot failed (is Debian's gnuplot installed?); no plot written\n");
    return false;
  }
  if (std::rename(tmp.c_str(), png.c_str()) != 0) {
    std::fprintf(stderr, "boomrt envelope: cannot write %s\n", png.c_str());
    std::remove(tmp.c_str());
    return false;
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
      for (int i = 0; i < N; ++i) {
        const auto k = static_cast<std::size_t>(i);
        q[i] = m.model.type[k] == JointType::kPrismatic ? m.model.q_max[k] : m.model.q_min[k];
      }
    }
    double roll = 0, pitch = 0, step = 5;
    if (!read_number("envelope", args, "slope-roll", 0.0, roll) ||
        !read_number("envelope", args, "slope-pitch", 0.0, pitch) ||
        !read_number("envelope", args, "step-deg", 5.0, step) || !check_joint_limits("envelope", args, m, q, 0)) {
      return kUsageExitCode;
    }
    if (!(step >= 0.1 && step <= 90)) {
      std::fprintf(stderr, "boomrt envelope: --step-deg must be between 0.1 and 90 (got %g)\n", step);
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
    }
    std::size_t worst = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (rows[i].a.stability.force_angle_Nrad < rows[worst].a.stability.force_angle_Nrad) worst = i;
    }
    if (const auto png = args.value("plot")) {
      if (!plot_envelope(*png, rows, m.config.boom.payload.mass_kg)) return 1;
    }
    if (args.has("json")) {
      JsonWriter j;
      j.begin_object();
      j.key("config").value(path);
      j.key("pose").numbers(q);
      j.key("payload_kg").value(m.config.boom.payload.mass_kg);
      j.key("slope_roll_rad").value(roll);
      j.key("slope_pitch_rad").value(pitch);
      j.key("angles_deg").begin_array();
      for (const Row& r : rows) j.value(r.angle_deg);
      j.end_array();
      j.key("min_load_ratio").begin_array();
      for (const Row& r : rows) j.value(r.a.stability.min_load_ratio);
      j.end_array();
      j.key("cop_margin_m").begin_array();
      for (const Row& r : rows) j.value(r.a.stability.cop_margin_m);
      j.end_array();
      j.key("force_angle").begin_array();
      for (const Row& r : rows) j.value(r.a.stability.force_angle_Nrad);
      j.end_array();
      j.key("tip_over").begin_array();
      for (const Row& r : rows) j.value(r.a.stability.tip_over);
      j.end_array();
      j.key("worst_angle_deg").value(rows[worst].angle_deg);
      j.key("worst_force_angle").value(rows[worst].a.stability.force_angle_Nrad);
      j.key("worst_critical_edge").value(truck::edge_name(rows[worst].a.stability.critical_edge));
      j.end_object();
      std::printf("%s\n", j.str().c_str());
      return 0;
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
  Args args;
  std::string error;
  if (!args.parse(argc, argv, 2, kOptions, error)) {
    std::fprintf(stderr, "boomrt envelope: %s\n", error.c_str());
    return kUsageExitCode;
  }
  if (args.has("help")) {
    print_help();
    return 0;
  }
  std::string path;
  if (!machine_file_arg(args, path)) return config::kConfigExitCode;
  return with_joint_count(path, RunEnvelope{args, path});
}

}  // namespace boomrt::cli
