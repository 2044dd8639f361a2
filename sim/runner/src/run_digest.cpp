#include "boomrt/sim/run_digest.hpp"

#include <string>

#include "boomrt/sim/controller_mode_name.hpp"

namespace boomrt::cli {
namespace {

// Why the boom did not settle, as far as the ECU says (empty when it does not say).
template <int N>
std::string unsettled_reason(const ClosedLoop<N>& loop) {
  const sim::EcuTelemetry& tel = loop.telemetry();
  if (tel.controller_status.has && tel.controller_status.value.mode == can::ControllerMode::kFault) {
    const auto cause = static_cast<control::FaultCause>(tel.controller_status.value.fault_code & 0xFFU);
    return std::string(": the ECU latched FAULT (") + control::to_string(cause) + ")";
  }
  if (tel.controller_status.has && tel.controller_status.value.mode != can::ControllerMode::kActive) {
    return std::string(": the ECU is in ") + controller_mode_name(tel.controller_status.value.mode);
  }
  const ecu::EcuNode<double, N>* ecu = loop.ecu();
  if (ecu && ecu->output().counters.overload_refused_set_points > 0) {
    return ": the set point was refused (payload over the rated capacity)";
  }
  if (ecu && ecu->output().counters.set_points_refused > 0) return ": a set point was refused";
  if (tel.envelope_status.has && tel.envelope_status.value.reason != can::EnvelopeState::kClear &&
      tel.envelope_status.value.velocity_scale < 1.0) {
    return ": the stability envelope holds the move back";
  }
  return "";
}

// One line a tip or rebalance request: what the ECU said and where the plant's tip went.
void print_tip_request(std::FILE* out, const TipRequestStats& r) {
  const Vec3<double>& t = r.target_m;
  std::fprintf(out, "  tip %-9s (%.3f, %.3f, %.3f) m at %.2f s: ", to_string(r.kind), t.x(), t.y(), t.z(), r.time_s);
  if (!r.status) {
    std::fprintf(out, "no TipStatus of it came back\n");
    return;
  }
  const can::TipStatus<double>& st = *r.status;
  std::fprintf(out, "%s", can::to_string(st.state));
  if (st.state == can::TipState::kRefused) std::fprintf(out, " (%s)", can::to_string(st.refusal));
  if (st.path != can::TipPath::kNone) std::fprintf(out, " by %s", can::to_string(st.path));
  std::fprintf(out, ", tip %.1f mm off", (r.end_tip_m - t).norm() * 1e3);
  if (r.kind == SetPointKind::kRebalance) std::fprintf(out, " (at most %.1f mm on the way)", r.max_deviation_m * 1e3);
  if (st.state == can::TipState::kRefused && st.path == can::TipPath::kNone) {
    std::fprintf(out, "\n");  // no shape was chosen: no ratios to tell
    return;
  }
  std::fprintf(out, "\n    ECU: min wheel-load ratio %.3f, the nearest shape's %.3f; the truck's %.3f -> %.3f\n",
               st.min_load_ratio, st.naive_min_load_ratio, r.start_min_load_ratio, r.end_min_load_ratio);
}

template <int N>
void print_step_response(std::FILE* out, const ClosedLoop<N>& loop, const SettlingMeter<N>& meter) {
  using Vec = VecN<double, N>;
  const ecu::EcuNode<double, N>* ecu = loop.ecu();
  const auto& names = loop.machine().config.joint_names;
  const std::optional<double> ts = meter.settling_time_s();
  if (ts) {
    std::fprintf(out, "  settled (every joint within 0.5 deg / 5 mm of its set point) %.3f s after the set point\n", *ts);
  } else {
    std::fprintf(out, "  NOT settled within 0.5 deg / 5 mm by the end of the run%s\n", unsettled_reason(loop).c_str());
  }
  if (ecu && ecu->output().counters.moves_resumed > 0) {
    std::fprintf(out, "  the move a HOLD interrupted was resumed %u time(s): the set point stands\n",
                 static_cast<unsigned>(ecu->output().counters.moves_resumed));
  }
  const Vec os = meter.overshoot_percent();
  const Vec sse = meter.steady_state_error();
  std::fprintf(out, "  %-12s %14s %12s %18s\n", "joint", "set point", "overshoot", "steady-state error");
  for (std::size_t i = 0; i < static_cast<std::size_t>(N); ++i) {
    const bool pri = loop.machine().model.type[i] == JointType::kPrismatic;
    const double k = pri ? 1.0 : 180.0 / 3.14159265358979323846;
    std::fprintf(out, "  %-12s %10.4f %-3s %10.2f %% %14.4f %s\n", names[i].c_str(),
                 meter.target()[static_cast<int>(i)] * k, pri ? "m" : "deg", os[static_cast<int>(i)],
                 sse[static_cast<int>(i)] * k, pri ? "m" : "deg");
  }
}

}  // namespace

template <int N>
void print_run_digest(std::FILE* out, const ClosedLoop<N>& loop, const RunStatistics<N>& stats) {
  const Scenario& s = loop.scenario();
  const SettlingMeter<N>& meter = stats.meter();
  std::fprintf(out, "\n%s (%s): %s\n", s.name.c_str(), ecu::to_string(loop.options().controller),
               s.description.c_str());
  // The joint set points' step response (not for a run of tip requests only), then the tip requests.
  if (meter.has_set_point() || stats.tip_requests().empty()) print_step_response(out, loop, meter);
  for (const TipRequestStats& r : stats.tip_requests()) print_tip_request(out, r);
  std::fprintf(out, "  stability: min CoP margin %.3f m, min wheel-load ratio %.3f%s%s\n", stats.min_cop_margin_m(),
               stats.min_load_ratio(), stats.any_lifted() ? ", a wheel LIFTED" : "", stats.tipped() ? ", TIP-OVER" : "");
  for (const FaultReaction& r : stats.reactions()) {
    std::fprintf(out, "  fault %-15s %.3f-%.3f s: ", r.kind.c_str(), r.start_s, r.end_s);
    if (r.detected_after_ms) {
      std::fprintf(out, "ECU -> %s after %.0f ms", r.reaction.c_str(), *r.detected_after_ms);
    } else {
      std::fprintf(out, "ECU stayed running");
    }
    if (r.recovered_at_s) std::fprintf(out, ", running again at %.3f s", *r.recovered_at_s);
    std::fprintf(out, "\n");
  }
  std::fprintf(out, "  files: %s/run.csv, summary.json, *.png\n", loop.options().out_dir.c_str());
}

template void print_run_digest<4>(std::FILE*, const ClosedLoop<4>&, const RunStatistics<4>&);
template void print_run_digest<5>(std::FILE*, const ClosedLoop<5>&, const RunStatistics<5>&);

}  // namespace boomrt::cli
