// boomrt-ecu: the ECU executable. Loads the machine file, sets up real-time
// scheduling, opens the SocketCAN interface, and runs the absolute-deadline loop
// with the ECU tick until SIGINT/SIGTERM (or --seconds). No simulation code.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "boomrt/hal/message_filters.hpp"
#include "boomrt/hal/monotonic_clock.hpp"
#include "boomrt/hal/socketcan_bus.hpp"
#include "boomrt/machine_file/default_machine_file.hpp"
#include "boomrt/machine_file/executive_config.hpp"
#include "boomrt/machine_file/machine_config.hpp"
#include "boomrt/machine_file/tilt_sensor_config.hpp"
#include "boomrt/platform/monotonic_time_source.hpp"
#include "boomrt/platform/periodic_loop.hpp"
#include "boomrt/platform/realtime_setup.hpp"
#include "boomrt/platform/shutdown_signal.hpp"
#include "boomrt/platform/stats_report.hpp"
#include "boomrt/tool_options/option_parser.hpp"
#include "boomrt/truck/build_truck.hpp"
#include "boomrt/version.hpp"
#include "ecu_tick.hpp"

namespace {

using namespace boomrt;

constexpr int kExitCan = 3;

const char* usage() {
  return "usage: boomrt-ecu --can IFNAME [--config FILE] [--controller LAW] [--rate HZ] [--priority P]\n"
         "                  [--cpu N] [--no-rt] [--seconds S]\n"
         "       boomrt-ecu --version | --help\n"
         "  --can IFNAME   SocketCAN interface (e.g. can0, vcan0)\n"
         "  --config FILE  machine file (default: share/boomrt/config/f450_boom.toml of the\n"
         "                 install or build tree, beside this executable)\n"
         "  --controller LAW  pd | pd-gravity | computed-torque (default: the file's [control] law)\n"
         "  --rate HZ      control rate, 1..10000 (default 1000)\n"
         "  --priority P   SCHED_FIFO priority 1..99 (default 80)\n"
         "  --cpu N        pin the loop to CPU N\n"
         "  --no-rt        no SCHED_FIFO / mlockall (development machines)\n"
         "  --seconds S    stop after S seconds (default: run until SIGINT/SIGTERM)\n"
         "exit: 0 stopped cleanly, 1 runtime failure, 2 bad arguments or config, 3 CAN unavailable\n";
}

struct EcuOptions {
  std::string can_interface;
  std::string config_path;  // empty: the default machine file
  bool controller_given = false;
  ecu::ControllerKind controller = ecu::ControllerKind::kPdGravity;
  double rate_hz = 1000;
  int priority = 80;
  int cpu = -1;
  bool rt = true;
  double seconds = 0;
};

const std::vector<tool_options::OptionSpec> kOptions = {
    {"can", true, ""},   {"config", true, ""}, {"controller", true, ""}, {"rate", true, ""}, {"priority", true, ""},
    {"cpu", true, ""},   {"no-rt", false, ""}, {"seconds", true, ""},    {"help", false, ""}, {"version", false, ""},
};

// Reads the options into `o`; false with `error` set on bad input.
bool read_options(const tool_options::Args& args, EcuOptions& o, std::string& error) {
  using tool_options::read_double;
  using tool_options::read_int;
  o.rt = !args.has("no-rt");
  o.can_interface = args.value("can").value_or("");
  if (o.can_interface.empty()) {
    error = "--can IFNAME is required";
    return false;
  }
  if (const auto c = args.value("config")) {
    if (c->empty()) {
      error = "--config needs a file";  // an empty path would mean the default file
      return false;
    }
    o.config_path = *c;
  }
  if (const auto law = args.value("controller")) {
    if (!ecu::controller_kind_from(law->c_str(), o.controller)) {
      error = "--controller needs pd, pd-gravity or computed-torque (got '" + *law + "')";
      return false;
    }
    o.controller_given = true;
  }
  return read_double(args, "rate", {1, 10000, false, "a rate in Hz in [1, 10000]"}, o.rate_hz, error) &&
         read_int(args, "priority", 1, 99, "a SCHED_FIFO priority in 1..99", o.priority, error) &&
         read_int(args, "cpu", 0, 1023, "a CPU number in 0..1023", o.cpu, error) &&
         read_double(args, "seconds", {0, 1e7, true, "a duration in (0, 1e7] s"}, o.seconds, error);
}

// The node's record of its state changes, oldest first, on CLOCK_MONOTONIC (the
// loop's clock): the integrator's account of what the ECU did, including changes
// whose status frames the bus never carried.
void print_transitions(std::FILE* out, const ecu::Node::Transitions& log) {
  std::fprintf(out, "  transitions: %u recorded, %zu kept, %u overwritten\n", log.recorded(), log.size(),
               log.overwritten());
  for (std::size_t i = 0; i < log.size(); ++i) {
    const ecu::StateTransition& t = log.at(i);
    std::fprintf(out, "  transition: t=%llu.%06llu s tick %u %s -> %s", static_cast<unsigned long long>(t.time_us / 1000000U),
                 static_cast<unsigned long long>(t.time_us % 1000000U), t.tick, control::to_string(t.from),
                 control::to_string(t.to));
    if (t.to == control::SystemState::kFault) {
      std::fprintf(out, " (cause %u: %s)", static_cast<unsigned>(t.cause), control::to_string(t.cause));
    }
    std::fputc('\n', out);
  }
}

}  // namespace

int main(int argc, char** argv) {
  EcuOptions opt;
  tool_options::Args args;
  if (const auto done = tool_options::parse_or_answer("boomrt-ecu", usage(), BOOMRT_VERSION_STRING, argc, argv, 1,
                                                      kOptions, args)) {
    return *done;
  }
  std::string error;
  if (!read_options(args, opt, error)) return tool_options::usage_error("boomrt-ecu", error);

  // Configuration: a 5-joint boom (the compiled joint count).
  int joints = 0;
  config::ConfigError err;
  if (!config::machine_file_and_joint_count(opt.config_path, joints, err)) {
    std::fprintf(stderr, "boomrt-ecu: %s\n", err.to_string().c_str());
    return config::kConfigExitCode;
  }
  if (joints != ecu::kJoints) {
    std::fprintf(stderr, "boomrt-ecu: %s: %d joints; this ECU build is for %d\n", opt.config_path.c_str(), joints,
                 ecu::kJoints);
    return config::kConfigExitCode;
  }
  auto machine = std::make_unique<config::MachineConfig<ecu::kJoints>>();
  auto model = std::make_unique<Model<double, ecu::kJoints>>();
  auto truck_model = std::make_unique<truck::TruckModel<double>>();
  if (!config::load_machine<ecu::kJoints>(opt.config_path, *machine, err) ||
      !config::build_model_from(*machine, *model, err)) {
    std::fprintf(stderr, "boomrt-ecu: %s\n", err.to_string().c_str());
    return config::kConfigExitCode;
  }
  truck::TruckField field = truck::TruckField::kNone;
  if (truck::build_truck(machine->truck, *truck_model, &field) != truck::BuildStatus::kOk) {
    std::fprintf(stderr, "boomrt-ecu: %s: %s: truck model refused\n", opt.config_path.c_str(),
                 truck::truck_field_key(field));
    return config::kConfigExitCode;
  }
  ecu::ExecutiveConfig<double, ecu::kJoints> ecfg =
      config::executive_config_from(*machine, *model, 1.0 / opt.rate_hz);
  if (opt.controller_given) ecfg.controller = opt.controller;
  const ecu::TiltSensorSetup tilt = config::tilt_sensor_setup_from(machine->tilt);

  // CAN: all set-up before the loop; a missing interface is fatal, a down one is not.
  hal::MonotonicClock clock;
  auto bus = std::make_unique<hal::SocketCanBus>(clock);
  hal::SocketCanConfig can_cfg;
  const can::CanAddressing addressing{};
  if (!ecu::ecu_socket_config(addressing, tilt, can_cfg)) {
    std::fprintf(stderr, "boomrt-ecu: the receive filter needs more than %zu entries\n", hal::CanFilterList::kMaxFilters);
    return kExitCan;
  }
  const hal::CanStatus open = bus->open(opt.can_interface.c_str(), can_cfg);
  if (open == hal::CanStatus::kLinkDown) {
    std::fprintf(stderr, "boomrt-ecu: %s is down; the loop runs and the bus reopens when it comes up\n",
                 opt.can_interface.c_str());
  } else if (open != hal::CanStatus::kOk) {
    std::fprintf(stderr, "boomrt-ecu: cannot open CAN interface '%s': %s%s%s\n", opt.can_interface.c_str(),
                 hal::to_string(open), bus->last_errno() != 0 ? ": " : "",
                 bus->last_errno() != 0 ? std::strerror(bus->last_errno()) : "");
    return kExitCan;
  }

  if (!platform::install_shutdown_handlers()) {
    std::perror("boomrt-ecu: sigaction");
    return 1;
  }
  platform::RealtimeConfig rc;
  rc.sched_fifo = opt.rt;
  rc.lock_memory = opt.rt;
  rc.priority = opt.priority;
  rc.cpu = opt.cpu;
  const platform::RealtimeReport rt = platform::setup_realtime(rc);
  std::fprintf(stderr, "boomrt-ecu: %s at %.0f Hz, ", opt.can_interface.c_str(), opt.rate_hz);
  platform::print_realtime_report(stderr, rt);

  auto node = std::make_unique<ecu::Node>();
  if (!node->set_tilt_sensor(tilt)) {
    std::fprintf(stderr, "boomrt-ecu: %s: sensors.tilt: tilt sensor configuration refused\n", opt.config_path.c_str());
    return config::kConfigExitCode;
  }
  if (!tilt.present) {
    std::fprintf(stderr, "boomrt-ecu: %s: sensors.tilt.present = false: level ground assumed\n",
                 opt.config_path.c_str());
  }
  const ecu::ExecutiveConfigError ce = node->configure(*model, *truck_model, ecfg, addressing, clock.now_us());
  if (ce != ecu::ExecutiveConfigError::kOk) {
    std::fprintf(stderr, "boomrt-ecu: %s: executive configuration: %s%s%s\n", opt.config_path.c_str(),
                 ecu::to_string(ce), ce == ecu::ExecutiveConfigError::kFault ? ": [control.fault] at this --rate: " : "",
                 ce == ecu::ExecutiveConfigError::kFault ? control::to_string(control::validate(ecfg.fault)) : "");
    return config::kConfigExitCode;
  }
  std::fprintf(stderr, "boomrt-ecu: controller %s\n", ecu::to_string(ecfg.controller));
  auto tick = std::make_unique<ecu::EcuTick>(*bus, *node);
  platform::MonotonicTimeSource time;
  platform::LoopConfig lc;
  lc.period_ns = static_cast<std::uint64_t>(std::llround(1e9 / opt.rate_hz));
  lc.first_release_delay_ns = lc.period_ns;
  lc.max_ticks = opt.seconds > 0 ? static_cast<std::uint64_t>(std::llround(opt.seconds * opt.rate_hz)) : 0;
  platform::PeriodicLoop loop(time, lc);
  const platform::LoopExit exit = loop.run(*tick, platform::shutdown_flag());
  platform::release_cpu_dma_latency();

  std::fprintf(stderr, "boomrt-ecu: loop ended: %s\n", platform::to_string(exit));
  platform::print_loop_report(stderr, loop.statistics().snapshot());
  const ecu::EcuTickCounters& c = tick->counters();
  std::fprintf(stderr, "  can: %llu frames received, %llu receive errors, %llu send errors, %llu stale periods\n",
               static_cast<unsigned long long>(c.frames_received), static_cast<unsigned long long>(c.receive_errors),
               static_cast<unsigned long long>(c.send_errors), static_cast<unsigned long long>(c.stale_periods));
  const ecu::EcuNodeCounters& n = node->counters();
  std::fprintf(stderr, "  node: %u ticks, %u frames rejected (E2E), %u set points, %u resets requested, state %s\n",
               n.ticks, n.frames_rejected, n.set_points, n.reset_requests,
               control::to_string(node->output().fault.state));
  const control::EstimatorCounters& ec = node->executive().estimator_counters();
  std::fprintf(stderr,
               "  estimator: %u samples accepted, %u missed, %u refused as jumps, %u non-finite, %u re-acquired\n",
               ec.samples_accepted, ec.samples_missed, ec.rejected_jump, ec.rejected_non_finite, ec.reacquired);
  const can::TiltCounters& tc = node->tilt_sensor().counters();
  std::fprintf(stderr,
               "  tilt: %u SSI2 frames, %u accepted, %u foreign source, %u invalid, %u not fully functional, "
               "%u implausible (%u range, %u rate), %u timeouts, %u attitude-invalid ticks\n",
               n.tilt_frames, tc.accepted, tc.foreign_source, tc.bad_dlc + tc.sensor_error + tc.not_available + tc.out_of_range,
               tc.not_fully_functional, tc.implausible_range + tc.implausible_rate, tc.implausible_range,
               tc.implausible_rate, tc.timeout_events, n.attitude_invalid_ticks);
  const control::FaultCounters& fc = node->executive().fault_monitor().counters();
  std::fprintf(stderr, "  fault: %u holds, %u recoveries, %u faults, %u overrun ticks, %u resets (%u refused)\n",
               fc.holds, fc.recoveries, fc.faults, fc.overruns, fc.resets_accepted, fc.resets_refused);
  print_transitions(stderr, node->transitions());
  return exit == platform::LoopExit::kSleepFailed ? 1 : 0;
}
