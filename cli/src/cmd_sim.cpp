// boomrt sim: closed-loop runs of the boom and truck against the ECU, over CAN.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "boomrt/platform/shutdown_signal.hpp"
#include "boomrt/sim/machine_loader.hpp"
#include "boomrt/sim/run_plots.hpp"
#include "boomrt/sim/scenario.hpp"
#include "boomrt/sim/sim_run.hpp"
#include "commands.hpp"
#include "common_options.hpp"
#include "interrupted.hpp"
#include "joint_args.hpp"
#include "subcommand.hpp"

namespace boomrt::cli {
namespace {

const char* kDefaultScenarios = "paper-sim1,paper-sim2";

const std::vector<OptionSpec> kOptions = {
    {"scenario", true, "built-in scenario name(s), comma-separated, or a scenario .toml file\n"
                       "                             (default paper-sim1,paper-sim2)"},
    kConfigOption,
    {"out", true, "output folder (default sim-out); with several scenarios, one sub-folder each"},
    {"duration", true, "simulated time [s] instead of the scenario's"},
    {"controller", true, "pd | pd-gravity | computed-torque (default: the scenario's, else the machine file's)"},
    {"can", true, "real time over this SocketCAN interface (e.g. vcan0) against a separate boomrt-ecu;\n"
                  "                             default: lockstep with the ECU in this process over the in-process bus"},
    {"rate", true, "control rate [Hz] (default 1000)"},
    {"ecu-phase-us", true, "lockstep with the ECU as a loop of its own: its releases this long after the\n"
                           "                             plant's period starts [us] (two programs free-running at one rate)"},
    {"ecu-jitter-us", true, "with --ecu-phase-us: each ECU tick wakes a seeded uniform [0, J] us late (default 0)"},
    {"ecu-skip-rate", true, "with --ecu-phase-us: probability that the ECU skips a release (default 0)"},
    {"seed", true, "with --ecu-phase-us: seed of the jitter and skips (default 1)"},
    {"frame-gap-us", true, "with --ecu-phase-us: the boom node's frames leave this far apart [us] (default 0:\n"
                           "                             at once), so an ECU tick can fall inside a sample"},
    {"integrator", true, "fixed (RK4 substeps, default) | dopri (Dormand-Prince 5(4), rtol 1e-8)"},
    {"payload-estimation", true, "on | off: the ECU estimates the payload, or believes the machine file's\n"
                                 "                             [boom.payload] (default: the file's [control.payload] estimate)"},
    {"candump", true, "capture the bus in FILE, candump -L log format (every frame both directions;\n"
                      "                             with --can, what this process sends and receives); one scenario"},
    {"no-plots", false, "skip the PNG plots"},
    {"json", false, "print each run's summary.json to stdout instead of the table"},
    kHelpOption,
};

void print_help() {
  std::printf(
      "usage: boomrt sim [--scenario NAME[,NAME..]|FILE.toml] [--config FILE] [--out DIR]\n"
      "                  [--duration S] [--controller pd|pd-gravity|computed-torque]\n"
      "                  [--can IFACE] [--rate HZ] [--integrator fixed|dopri] [--candump FILE]\n"
      "                  [--no-plots] [--json]\n"
      "                  [--ecu-phase-us P [--ecu-jitter-us J] [--ecu-skip-rate R] [--seed S]\n"
      "                   [--frame-gap-us G]]\n\n"
      "Runs the boom and truck plant closed loop against the ECU. The plant talks to the\n"
      "controller only in CAN frames: it publishes joint positions as the boom's encoders\n"
      "would, takes joint commands, and the operator's set points go out as SetPoint frames.\n"
      "By default the ECU (the same code as boomrt-ecu) runs in this process in lockstep on\n"
      "the in-process bus, faster than real time; with --can the plant runs in real time on\n"
      "a SocketCAN interface and boomrt-ecu runs as its own process.\n\n"
      "built-in scenarios:\n"
      "  paper-sim1         the paper's Simulation 1: turntable 0 -> 60 deg\n"
      "  paper-sim2         the paper's Simulation 2: upper boom 0 -> 30 deg, turntable at 45 deg\n"
      "  slew-to-side       rated payload, extension out, slewed over the side\n"
      "  tip-over-approach  450 kg over the side, booms lowered and extended into the envelope's limit\n"
      "  unknown-overload   2.8x the rated load, the ECU told the rated load, the same approach\n"
      "  slope-5deg         5 deg roll, left side low: rated load slewed over the low side\n"
      "  tip-reach-side     rated load: a bucket-tip set point far over the side, the stability-optimal shape\n"
      "  tip-reach-side-nearest  the same with the shape nearest the start (no morphing)\n"
      "  rebalance          the nearest shape there, then a rebalance request: the tip held, the margin up\n\n"
      "Each run writes to its folder: run.csv (one row per period), summary.json (settling\n"
      "time, overshoot, final pose and wrenches, stability minima, fault reactions) and PNG\n"
      "plots (joint angles, torques, base moments and forces, wheel loads, stability).\n"
      "Scenario files: see sim/runner/src/scenario_file.cpp or docs/sim.md. Faults: sensor-silence,\n"
      "frozen-counter, counter-jump, crc-corruption, angle-jump, command-flood, bus-down, ecu-stall,\n"
      "tilt-silence, tilt-not-functional, tilt-jump.\n"
      "Exit status 2 on bad input, 1 when a run could not write its outputs.\n\noptions:\n%s",
      usage_lines(kOptions).c_str());
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string part = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!part.empty()) out.push_back(part);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

bool is_scenario_file(const std::string& s) {
  return s.size() > 5 && s.compare(s.size() - 5, 5, ".toml") == 0;
}

bool parse_controller(const std::string& text, ecu::ControllerKind& out) {
  for (ecu::ControllerKind k : {ecu::ControllerKind::kPd, ecu::ControllerKind::kPdGravity,
                                ecu::ControllerKind::kComputedTorque}) {
    if (text == ecu::to_string(k)) {
      out = k;
      return true;
    }
  }
  return false;
}

struct RunSim {
  const Args& args;
  std::string config_path;
  std::vector<std::string> scenarios;
  SimOptions base;
  bool controller_given = false;
  std::optional<bool> payload_estimation;  // --payload-estimation: overrides the machine file

  template <int N>
  int operator()() const {
    int exit_code = 0;
    for (const std::string& name : scenarios) {
      LoadedMachine<N> m;
      if (!load_machine<N>(config_path, m)) return config::kConfigExitCode;
      if (payload_estimation) m.config.control.executive.payload.estimate = *payload_estimation;
      Scenario s;
      std::string error;
      if (is_scenario_file(name)) {
        config::ConfigError err;
        if (!load_scenario_file(name, N, s, err)) {
          std::fprintf(stderr, "boomrt sim: %s\n", err.to_string().c_str());
          return config::kConfigExitCode;
        }
      } else if (!builtin_scenario<N>(name, m.model, s, error)) {
        std::fprintf(stderr, "boomrt sim: --scenario: %s\n", error.c_str());
        return kUsageExitCode;
      }
      if (!check_scenario<N>(s, m.model, error)) {
        std::fprintf(stderr, "boomrt sim: %s\n", error.c_str());
        return kUsageExitCode;
      }
      if (s.payload_kg && !(*s.payload_kg <= kMaxPayloadKg)) {
        std::fprintf(stderr, "boomrt sim: scenario '%s': payload = %g kg is above %g kg, the range the models compute\n",
                     s.name.c_str(), *s.payload_kg, kMaxPayloadKg);
        return kUsageExitCode;
      }
      SimOptions o = base;
      // The law: --controller, else the scenario's, else the machine file's.
      if (!controller_given) o.controller = m.config.control.executive.controller;
      if (!controller_given && s.controller) parse_controller(*s.controller, o.controller);
      o.out_dir = scenarios.size() > 1 ? base.out_dir + "/" + s.name : base.out_dir;
      std::error_code ec;
      std::filesystem::create_directories(o.out_dir, ec);
      if (ec) {
        std::fprintf(stderr, "boomrt sim: --out: cannot create %s: %s\n", o.out_dir.c_str(), ec.message().c_str());
        return kUsageExitCode;
      }
      if (!remove_stale_run_files(o.out_dir, error)) {
        std::fprintf(stderr, "boomrt sim: --out: %s\n", error.c_str());
        return kUsageExitCode;
      }
      truck::TruckModel<double> tm;
      if (!build_truck_model(m, tm)) return config::kConfigExitCode;
      auto run = std::make_unique<SimRun<N>>(m, tm, s, o);
      if (!run->prepare(error)) {
        std::fprintf(stderr, "boomrt sim: %s: %s\n", s.name.c_str(), error.c_str());
        return o.can_interface.empty() ? config::kConfigExitCode : 3;
      }
      const int rc = run->run(&platform::shutdown_flag());
      if (rc != 0) exit_code = rc;
      if (args.has("json")) {
        std::fputs(run->summary_json().c_str(), stdout);
      } else if (rc == 0) {
        run->print_digest(stdout);
      }
      // Interrupted, in the loop or while plotting: the run's files say so (summary "interrupted").
      if (platform::shutdown_requested()) return interrupted_exit("sim", "");
    }
    return exit_code;
  }
};

}  // namespace

int cmd_sim(int argc, char** argv) {
  Args args;
  if (const auto done = parse_subcommand("sim", argc, argv, kOptions, print_help, args)) return *done;
  std::string path;
  if (!machine_file_arg(args, path)) return config::kConfigExitCode;
  RunSim r{args, path, {}, {}, false, {}};
  r.scenarios = split(args.value("scenario").value_or(kDefaultScenarios));
  if (r.scenarios.empty()) {
    std::fprintf(stderr, "boomrt sim: --scenario needs a name or a file\n");
    return kUsageExitCode;
  }
  r.base.out_dir = args.value("out").value_or("sim-out");
  if (const auto c = args.value("controller")) {
    if (!parse_controller(*c, r.base.controller)) {
      std::fprintf(stderr, "boomrt sim: --controller: '%s' is not pd, pd-gravity or computed-torque\n", c->c_str());
      return kUsageExitCode;
    }
    r.controller_given = true;
  }
  if (!read_number("sim", args, "duration", {0, 3600, true, "a time in s: --duration must be in (0, 3600] s"}, 0.0,
                   r.base.duration_s) ||
      !read_number("sim", args, "rate", {10, 10000, false, "a rate in Hz: --rate must be in [10, 10000] Hz"}, 1000.0,
                   r.base.rate_hz)) {
    return kUsageExitCode;
  }
  if (const auto i = args.value("integrator")) {
    if (*i != "fixed" && *i != "dopri") {
      std::fprintf(stderr, "boomrt sim: --integrator: '%s' is not fixed or dopri\n", i->c_str());
      return kUsageExitCode;
    }
    r.base.dormand_prince = *i == "dopri";
  }
  if (args.has("ecu-phase-us")) {
    EcuTiming t;
    double seed = 1;
    if (!read_number("sim", args, "ecu-phase-us", kFiniteNumber, 0.0, t.phase_us) ||
        !read_number("sim", args, "ecu-jitter-us", kFiniteNumber, 0.0, t.jitter_us) ||
        !read_number("sim", args, "ecu-skip-rate", kFiniteNumber, 0.0, t.skip_rate) ||
        !read_number("sim", args, "seed", kFiniteNumber, 1.0, seed) ||
        !read_number("sim", args, "frame-gap-us", kFiniteNumber, 0.0, t.frame_gap_us)) {
      return kUsageExitCode;
    }
    const double period_us = 1e6 / r.base.rate_hz;
    if (!(t.phase_us >= 0 && t.phase_us < period_us)) {
      std::fprintf(stderr, "boomrt sim: --ecu-phase-us must be in [0, %.0f) us (one period)\n", period_us);
      return kUsageExitCode;
    }
    if (!(t.jitter_us >= 0 && t.jitter_us <= period_us)) {
      std::fprintf(stderr, "boomrt sim: --ecu-jitter-us must be in [0, %.0f] us (one period)\n", period_us);
      return kUsageExitCode;
    }
    if (!(t.frame_gap_us >= 0 && t.frame_gap_us * 8 <= period_us)) {
      std::fprintf(stderr, "boomrt sim: --frame-gap-us must be in [0, %.0f] us (8 frames in one period)\n",
                   period_us / 8);
      return kUsageExitCode;
    }
    if (!(t.skip_rate >= 0 && t.skip_rate <= 0.5)) {
      std::fprintf(stderr, "boomrt sim: --ecu-skip-rate must be in [0, 0.5]\n");
      return kUsageExitCode;
    }
    if (!(seed >= 0 && seed <= 9007199254740992.0 && seed == std::floor(seed))) {
      std::fprintf(stderr, "boomrt sim: --seed must be a whole number in [0, 2^53]\n");
      return kUsageExitCode;
    }
    t.seed = static_cast<std::uint64_t>(seed);
    r.base.ecu_timing = t;
  } else {
    for (const char* o : {"ecu-jitter-us", "ecu-skip-rate", "seed", "frame-gap-us"}) {
      if (args.has(o)) {
        std::fprintf(stderr, "boomrt sim: --%s needs --ecu-phase-us\n", o);
        return kUsageExitCode;
      }
    }
  }
  r.base.can_interface = args.value("can").value_or("");
  if (r.base.ecu_timing && args.has("can")) {
    std::fprintf(stderr, "boomrt sim: --ecu-phase-us is for lockstep; with --can boomrt-ecu keeps its own time\n");
    return kUsageExitCode;
  }
  if (args.has("can") && r.base.can_interface.empty()) {
    std::fprintf(stderr, "boomrt sim: --can needs an interface name\n");
    return kUsageExitCode;
  }
  if (args.has("candump")) {
    r.base.candump_path = args.value("candump").value_or("");
    if (r.base.candump_path.empty()) {
      std::fprintf(stderr, "boomrt sim: --candump needs a file name\n");
      return kUsageExitCode;
    }
    if (r.scenarios.size() != 1) {
      std::fprintf(stderr, "boomrt sim: --candump captures one scenario's bus (got %zu scenarios)\n",
                   r.scenarios.size());
      return kUsageExitCode;
    }
  }
  r.base.plots = !args.has("no-plots");
  if (const auto p = args.value("payload-estimation")) {
    if (*p != "on" && *p != "off") {
      std::fprintf(stderr, "boomrt sim: --payload-estimation: '%s' is not on or off\n", p->c_str());
      return kUsageExitCode;
    }
    r.payload_estimation = *p == "on";
  }
  // SIGINT/SIGTERM set the platform's atomic flag, which the run reads each period
  // (a second signal takes the default action).
  if (!platform::install_shutdown_handlers()) {
    std::fprintf(stderr, "boomrt sim: cannot install the SIGINT/SIGTERM handlers\n");
    return 1;
  }
  if (!args.has("json")) {
    std::printf("boomrt sim: %s, %s\n", r.config_path.c_str(),
                r.base.can_interface.empty() ? "lockstep over the in-process bus"
                                             : ("real time on " + r.base.can_interface).c_str());
  }
  return with_joint_count(r.config_path, r);
}

}  // namespace boomrt::cli
