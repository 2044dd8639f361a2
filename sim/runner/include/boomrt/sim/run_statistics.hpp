#pragma once
// What a simulation run keeps of its periods for its summary: the step response
// (SettlingMeter), the stability minima, how far the boom left the operator's path
// while the ECU ran, the ECU's payload estimates, and how the ECU reacted to each
// injected fault as the plant side saw it on the bus.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "boomrt/can/message_set.hpp"
#include "boomrt/sim/boom_truck_plant.hpp"
#include "boomrt/sim/ecu_telemetry.hpp"
#include "boomrt/sim/scenario.hpp"
#include "boomrt/sim/settling.hpp"

namespace boomrt::cli {

// How the ECU reacted to one injected fault, as the plant side saw it on the bus.
struct FaultReaction {
  std::string kind;
  double start_s = 0, end_s = 0;
  std::optional<double> detected_after_ms;  // first ECU state other than running after the start
  std::string reaction = "none";            // the states it went through, e.g. "hold->fault"
  std::string last_state;
  std::optional<double> recovered_at_s;     // back to running after the fault ended
  std::uint64_t driven_while_not_running = 0;  // periods in effort mode in which a joint sped up
                                                // while the ECU reported it was not running
};

// One tip or rebalance request over its window: from when it went out to the next
// request (of either kind) or the end of the run.
struct TipRequestStats {
  std::size_t entry = 0;                   // the scenario's set point index
  SetPointKind kind = SetPointKind::kTipStable;
  double time_s = 0;                       // sent
  std::uint8_t sequence = 0;               // its TipSetPoint sequence
  Vec3<double> target_m = Vec3<double>::Zero();  // the entry's tip; rebalance: the tip when it went out
  Vec3<double> start_tip_m = Vec3<double>::Zero();
  double start_min_load_ratio = 0;         // the plant's, when it went out
  std::optional<can::TipStatus<double>> status;  // the last TipStatus of its sequence the operator received
  Vec3<double> end_tip_m = Vec3<double>::Zero();  // at the window's end
  double end_min_load_ratio = 0;
  double max_deviation_m = 0;              // the reached tip's largest distance from start_tip_m
  bool open = true;
};

template <int N>
class RunStatistics {
 public:
  using Vec = VecN<double, N>;

  // `boom` sets the settling bands; one FaultReaction per fault of `scenario`.
  RunStatistics(const Model<double, N>& boom, const Scenario& scenario);

  // The joint speeds before the first period (the plant's start).
  void start(const Vec& qd0) { last_qd_ = qd0; }
  // The operator's set point `target` went out at t_s with the boom at q.
  void set_point(double t_s, const Vec& target, const Vec& q);
  // The scenario's tip entry `p` went out at t_s as the TipSetPoint of `sequence`,
  // the boom's tip at tip_m and the plant's minimum wheel-load ratio at ratio.
  void tip_request(double t_s, std::size_t entry, const ScenarioSetPoint& p, std::uint8_t sequence,
                   const Vec3<double>& tip_m, double ratio);
  // One period: the plant's state at t_s, the actuators' command, the ECU's telemetry
  // as the boom node received it (t0_us: the bus time of t = 0), the tip the joints reach.
  void observe(double t_s, const sim::ActuatorCommand<N>& cmd, const sim::PlantSample<N>& p,
               const sim::EcuTelemetry& tel, std::uint64_t t0_us, const Vec3<double>& tip_m);

  const SettlingMeter<N>& meter() const { return meter_; }
  const std::vector<FaultReaction>& reactions() const { return reactions_; }
  const std::vector<TipRequestStats>& tip_requests() const { return tip_requests_; }
  double min_cop_margin_m() const { return min_cop_margin_m_; }
  double min_load_ratio() const { return min_load_ratio_; }
  bool any_lifted() const { return any_lifted_; }
  bool tipped() const { return tipped_; }
  double min_force_angle_Nrad() const { return min_force_angle_Nrad_; }
  double min_applied_force_angle_Nrad() const { return min_applied_force_angle_Nrad_; }
  std::uint64_t applied_tip_over_periods() const { return applied_tip_over_periods_; }
  std::uint64_t effort_periods() const { return effort_periods_; }
  double max_path_deviation() const { return max_path_deviation_; }
  // The worst |estimate - true_kg| PayloadEstimate reported from t_s >= from_s; -1 when none.
  double worst_payload_error_kg(double from_s, double true_kg) const;

 private:
  void follow_path(const Vec& q, bool running);
  void follow_tip(const sim::PlantSample<N>& p, const sim::EcuTelemetry& tel, const Vec3<double>& tip_m);
  void close_tip_request();

  SettlingMeter<N> meter_;
  std::vector<FaultReaction> reactions_;
  std::vector<TipRequestStats> tip_requests_;
  // The operator's path: from where the boom was when the set point went out to the
  // set point. Its box is where the boom may be while the ECU runs.
  Vec path_from_ = Vec::Zero();
  Vec path_to_ = Vec::Zero();
  bool have_path_ = false;
  double max_path_deviation_ = 0;  // [rad or m] outside the box while running
  double min_cop_margin_m_ = 1e300;
  double min_load_ratio_ = 1e300;
  bool any_lifted_ = false;
  bool tipped_ = false;
  double min_force_angle_Nrad_ = 1e300;
  double min_applied_force_angle_Nrad_ = 1e300;
  std::uint64_t applied_tip_over_periods_ = 0;
  std::uint64_t effort_periods_ = 0;
  Vec last_qd_ = Vec::Zero();
  // The ECU's payload estimate as PayloadEstimate reported it (time, mass).
  std::vector<std::pair<double, double>> payload_estimates_;
};

extern template class RunStatistics<4>;
extern template class RunStatistics<5>;

}  // namespace boomrt::cli
