#include "boomrt/sim/run_statistics.hpp"

#include <cmath>

#include "boomrt/sim/controller_mode_name.hpp"

namespace boomrt::cli {

template <int N>
RunStatistics<N>::RunStatistics(const Model<double, N>& boom, const Scenario& scenario) : meter_(boom) {
  for (const ScenarioFault& f : scenario.faults) {
    FaultReaction r;
    r.kind = f.kind;
    r.start_s = f.start_s;
    r.end_s = f.end_s;
    reactions_.push_back(r);
  }
}

template <int N>
void RunStatistics<N>::set_point(double t_s, const Vec& target, const Vec& q) {
  close_tip_request();  // a joint set point takes over from a tip move
  meter_.set_point(t_s, target, q);
  path_from_ = q;
  path_to_ = target;
  have_path_ = true;
}

template <int N>
void RunStatistics<N>::close_tip_request() {
  if (!tip_requests_.empty()) tip_requests_.back().open = false;
}

template <int N>
void RunStatistics<N>::tip_request(double t_s, std::size_t entry, const ScenarioSetPoint& p, std::uint8_t sequence,
                                   const Vec3<double>& tip_m, double ratio) {
  close_tip_request();
  TipRequestStats r;
  r.entry = entry;
  r.kind = p.kind;
  r.time_s = t_s;
  r.sequence = sequence;
  r.target_m = p.kind == SetPointKind::kRebalance ? tip_m : Vec3<double>(p.tip_m[0], p.tip_m[1], p.tip_m[2]);
  r.start_tip_m = tip_m;
  r.start_min_load_ratio = ratio;
  r.end_tip_m = tip_m;
  r.end_min_load_ratio = ratio;
  tip_requests_.push_back(r);
}

// The open tip request: its TipStatus, where the tip is and how far it left the start.
template <int N>
void RunStatistics<N>::follow_tip(const sim::PlantSample<N>& p, const sim::EcuTelemetry& tel,
                                  const Vec3<double>& tip_m) {
  if (tip_requests_.empty() || !tip_requests_.back().open) return;
  TipRequestStats& r = tip_requests_.back();
  if (tel.tip_status.has && tel.tip_status.value.sequence == r.sequence) r.status = tel.tip_status.value;
  r.end_tip_m = tip_m;
  r.end_min_load_ratio = p.stability.min_load_ratio;
  r.max_deviation_m = std::fmax(r.max_deviation_m, (tip_m - r.start_tip_m).norm());
}

template <int N>
void RunStatistics<N>::follow_path(const Vec& q, bool running) {
  if (!have_path_ || !running) return;
  for (int i = 0; i < N; ++i) {
    const double lo = std::fmin(path_from_[i], path_to_[i]);
    const double hi = std::fmax(path_from_[i], path_to_[i]);
    max_path_deviation_ = std::fmax(max_path_deviation_, std::fmax(lo - q[i], q[i] - hi));
  }
}

template <int N>
void RunStatistics<N>::observe(double t_s, const sim::ActuatorCommand<N>& cmd, const sim::PlantSample<N>& p,
                               const sim::EcuTelemetry& tel, std::uint64_t t0_us, const Vec3<double>& tip_m) {
  meter_.sample(t_s, p.q);
  follow_tip(p, tel, tip_m);
  min_cop_margin_m_ = std::fmin(min_cop_margin_m_, p.stability.cop_margin_m);
  min_load_ratio_ = std::fmin(min_load_ratio_, p.stability.min_load_ratio);
  for (bool l : p.wheel_loads.lifted) any_lifted_ = any_lifted_ || l;
  tipped_ = tipped_ || p.stability.tip_over;
  min_force_angle_Nrad_ = std::fmin(min_force_angle_Nrad_, p.stability.force_angle_Nrad);
  min_applied_force_angle_Nrad_ = std::fmin(min_applied_force_angle_Nrad_, p.stability.applied_force_angle_Nrad);
  applied_tip_over_periods_ += p.stability.applied_tip_over ? 1U : 0U;
  if (cmd.mode == sim::ActuatorMode::kEffort) ++effort_periods_;
  const bool known = tel.controller_status.has;
  const can::ControllerMode mode = known ? tel.controller_status.value.mode : can::ControllerMode::kInit;
  const bool running = known && mode == can::ControllerMode::kActive;
  follow_path(p.q, running);
  if (tel.payload_estimate.has) {
    const double at_s = static_cast<double>(tel.payload_estimate.time_us - t0_us) * 1e-6;
    if (payload_estimates_.empty() || payload_estimates_.back().first != at_s) {
      payload_estimates_.emplace_back(at_s, tel.payload_estimate.value.mass_kg);
    }
  }
  for (FaultReaction& r : reactions_) {
    if (t_s + 1e-9 < r.start_s) continue;
    const std::string state = known ? controller_mode_name(mode) : "silent";
    if (!r.detected_after_ms && !running) {
      r.detected_after_ms = (t_s - r.start_s) * 1e3;
      r.reaction = state;
      r.last_state = state;
    } else if (r.detected_after_ms && !r.recovered_at_s && !running && state != r.last_state) {
      r.reaction += "->" + state;  // e.g. hold->fault
      r.last_state = state;
    }
    if (r.detected_after_ms && !r.recovered_at_s && t_s >= r.end_s && running) r.recovered_at_s = t_s;
    // Driven while the ECU said it was not running: a period in effort mode in which
    // some joint sped up (by more than 1 mrad/s or 1 mm/s); holding or braking is not driving.
    if (!running && cmd.mode == sim::ActuatorMode::kEffort &&
        (p.qd.cwiseAbs() - last_qd_.cwiseAbs()).maxCoeff() > 1e-3) {
      ++r.driven_while_not_running;
    }
  }
  last_qd_ = p.qd;
}

template <int N>
double RunStatistics<N>::worst_payload_error_kg(double from_s, double true_kg) const {
  double worst = -1;
  for (const auto& e : payload_estimates_) {
    if (e.first >= from_s) worst = std::fmax(worst, std::fabs(e.second - true_kg));
  }
  return worst;
}

template class RunStatistics<4>;
template class RunStatistics<5>;

}  // namespace boomrt::cli
