#pragma once
// The simulator's plant: the boom's forward dynamics coupled both ways to the 7-DOF
// truck (coupled_dynamics.hpp), integrated over one control period per advance()
// with the command held (zero-order hold).
//
// Integrators: fixed-step classical RK4 with `substeps` per period (the 1 kHz runs),
// or Dormand-Prince 5(4) with ode45's error norm and step control for accuracy
// checks (FSAL within a period; the first stage is re-evaluated at every period
// because the command changes there).
//
// Joints: in kEffort the commanded efforts act; kHold and kDisabled close the
// load-holding valves: every joint's rate goes to zero (a plastic impact that keeps
// the truck's generalised momentum) and the joints stay locked while the truck moves
// under the rigid boom. Joint limits are hard stops: a joint that crosses one is put
// back on it, its rate into the stop removed by the same plastic impact, and it
// rests there while the stop pushes (released when the stop would have to pull).
// Fixed-size state, no heap in advance().
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "boomrt/dynamics/boom.hpp"
#include "boomrt/sim/coupled_dynamics.hpp"
#include "boomrt/sim/dormand_prince.hpp"
#include "boomrt/sim/plant_types.hpp"
#include "boomrt/truck/truck.hpp"

namespace boomrt::sim {

template <int N>
class BoomTruckPlant {
 public:
  using State = PlantState<N>;
  using Layout = StateLayout<N>;
  using Flags = std::array<bool, static_cast<std::size_t>(N)>;

  // RK4's automatic step keeps h |lambda| at or below this for the fastest mode
  // bound (fastest_mode_radps()): about a tenth of RK4's real-axis stability limit, 2.78.
  static constexpr double kMaxStepTimesRate = 0.25;
  static constexpr int kMaxSubsteps = 100000;
  static constexpr long kMaxDpStepsPerPeriod = 200000;

  PlantStatus configure(const Model<double, N>& boom, const truck::TruckModel<double>& truck,
                        const truck::StabilityThresholds<double>& thresholds,
                        const PlantConfig& config);
  // Boom at rest at q0 (clamped into the limits), truck at rest in its static
  // equilibrium under it. status() says kTruckOutOfRange when no equilibrium exists.
  void reset(const VecN<double, N>& q0);
  // One control period with the command held. mode kEffort applies `effort`;
  // kHold and kDisabled lock every joint while the truck still moves.
  PlantStatus advance(const VecN<double, N>& effort, ActuatorMode mode);

  const PlantSample<N>& sample() const { return sample_; }
  const PlantCounters& counters() const { return counters_; }
  // Boom + truck kinetic + potential energy (springs, tires, gravity) [J].
  double total_energy_J() const;

  // Of the last configure(), reset() or advance().
  PlantStatus status() const { return status_; }
  // The check configure() failed, kNone when it passed.
  PlantConfigField config_error() const { return config_error_; }
  // RK4 substeps per period in use, and the mode-rate bound they came from [1/s].
  int substeps() const { return substeps_; }
  double fastest_mode_radps() const { return fastest_rate_; }
  // The full state (q, qd, truck positions, truck rates; coupled_dynamics.hpp's
  // layout) for tests and scenario start-ups; set_state() does not move joints out of
  // their limits (they are clamped) and refreshes the sample.
  const State& state() const { return y_; }
  void set_state(const State& y);

 private:
  void rebind() const { dyn_.bind(&boom_, &truck_, gravity_ground_); }
  // dy = f(y) with the held command; false when the system could not be solved.
  bool derivative(const State& y, State& dy);
  bool rk4_step(double h);
  PlantStatus dp_period();
  double dp_error(const State& y, const State& y_new, double h) const;
  // Clamps joints to their stops after a step, with the impact; true if it changed y_.
  bool enforce_stops();
  void refresh_sample();

  Model<double, N> boom_{};
  truck::TruckModel<double> truck_{};
  truck::StabilityThresholds<double> thresholds_{};
  PlantConfig config_{};
  Vec3<double> gravity_ground_ = Vec3<double>(0, 0, -9.80665);
  int substeps_ = 1;
  double fastest_rate_ = 0;
  bool configured_ = false;
  bool ready_ = false;  // configured and reset
  PlantConfigField config_error_ = PlantConfigField::kNone;
  PlantStatus status_ = PlantStatus::kBadConfig;

  mutable CoupledDynamics<N> dyn_{};
  CoupledResult<N> result_{};
  State y_ = State::Zero();
  StopFlags<N> stops_{};
  Flags hold_{};
  VecN<double, N> effort_ = VecN<double, N>::Zero();  // the effort acting this period
  ActuatorMode mode_ = ActuatorMode::kDisabled;
  bool locked_ = true;
  std::uint64_t period_index_ = 0;

  // Dormand-Prince workspace: stages and the step size carried between periods.
  std::array<State, 7> k_{};
  double h_dp_ = 0;

  PlantSample<N> sample_{};
  PlantCounters counters_{};
};

// ---------------------------------------------------------------------------
// Implementation

namespace detail {
inline bool finite(double x) { return std::isfinite(x); }
inline bool positive(double x) { return std::isfinite(x) && x > 0; }
inline bool non_negative(double x) { return std::isfinite(x) && x >= 0; }

// An upper bound on the fastest eigenvalue magnitude of the ride model: per corner
// the wheel-hop mode (spring and tire against the unsprung mass), and the body's
// heave, roll and pitch on the springs; each bounded by c/m + sqrt(k/m).
inline double fastest_truck_rate(const truck::TruckModel<double>& m) {
  double rate = 0;
  double kz = 0, cz = 0, kr = 0, cr = 0, kp = 0, cp = 0;
  for (std::size_t i = 0; i < truck::kCorners; ++i) {
    const double mu = m.unsprung_mass_kg[i];
    const double k = m.spring_rate_Npm[i] + m.tire_rate_Npm[i];
    const double c = m.damping_Nspm[i] + m.tire_damping_Nspm[i];
    rate = std::max(rate, c / mu + std::sqrt(k / mu));
    kz += m.spring_rate_Npm[i];
    cz += m.damping_Nspm[i];
    kr += m.spring_rate_Npm[i] * m.y_m[i] * m.y_m[i];
    cr += m.damping_Nspm[i] * m.y_m[i] * m.y_m[i];
    kp += m.spring_rate_Npm[i] * m.x_m[i] * m.x_m[i];
    cp += m.damping_Nspm[i] * m.x_m[i] * m.x_m[i];
  }
  rate = std::max(rate, cz / m.sprung_mass_kg + std::sqrt(kz / m.sprung_mass_kg));
  rate = std::max(rate, cr / m.roll_inertia_kgm2 + std::sqrt(kr / m.roll_inertia_kgm2));
  rate = std::max(rate, cp / m.pitch_inertia_kgm2 + std::sqrt(kp / m.pitch_inertia_kgm2));
  return rate;
}

inline bool truck_model_ok(const truck::TruckModel<double>& m) {
  bool ok = positive(m.sprung_mass_kg) && positive(m.roll_inertia_kgm2) &&
            positive(m.pitch_inertia_kgm2) && positive(m.cg_height_m) && positive(m.gravity_mps2);
  for (std::size_t i = 0; i < truck::kCorners; ++i) {
    ok = ok && finite(m.x_m[i]) && finite(m.y_m[i]) && positive(m.unsprung_mass_kg[i]) &&
         positive(m.spring_rate_Npm[i]) && positive(m.tire_rate_Npm[i]) &&
         non_negative(m.damping_Nspm[i]) && non_negative(m.tire_damping_Nspm[i]) &&
         finite(m.spring_preload_N[i]) && finite(m.static_load_N[i]);
  }
  return ok;
}

template <int N>
bool boom_model_ok(const Model<double, N>& m) {
  bool ok = positive(m.gravity_mps2) && positive(m.total_mass_kg) && m.mount_position_m.allFinite();
  for (std::size_t i = 0; i < static_cast<std::size_t>(N); ++i) {
    ok = ok && positive(m.mass_kg[i]) && finite(m.q_min[i]) && finite(m.q_max[i]) &&
         m.q_min[i] <= m.q_max[i];
  }
  return ok;
}
}  // namespace detail

template <int N>
PlantStatus BoomTruckPlant<N>::configure(const Model<double, N>& boom,
                                         const truck::TruckModel<double>& truck,
                                         const truck::StabilityThresholds<double>& thresholds,
                                         const PlantConfig& config) {
  configured_ = false;
  ready_ = false;
  PlantConfigField bad = PlantConfigField::kNone;
  if (!detail::positive(config.control_period_s) || config.control_period_s > 1.0) {
    bad = PlantConfigField::kControlPeriod;
  } else if (config.substeps < 0 || config.substeps > kMaxSubsteps) {
    bad = PlantConfigField::kSubsteps;
  } else if (!detail::positive(config.rtol) || !detail::positive(config.atol) || !(config.rtol < 1.0)) {
    bad = PlantConfigField::kTolerances;
  } else if (!detail::finite(config.slope_roll_rad) || !detail::finite(config.slope_pitch_rad) ||
             std::fabs(config.slope_roll_rad) >= 0.5 || std::fabs(config.slope_pitch_rad) >= 0.5) {
    bad = PlantConfigField::kSlope;
  } else if (truck::check_thresholds(thresholds, nullptr) != truck::TruckError::kOk) {
    bad = PlantConfigField::kThresholds;
  } else if (!detail::boom_model_ok(boom)) {
    bad = PlantConfigField::kBoomModel;
  } else if (!detail::truck_model_ok(truck)) {
    bad = PlantConfigField::kTruckModel;
  } else if (std::fabs(boom.gravity_mps2 - truck.gravity_mps2) > 1e-9 * truck.gravity_mps2) {
    bad = PlantConfigField::kGravityMismatch;
  }
  config_error_ = bad;
  if (bad != PlantConfigField::kNone) {
    status_ = PlantStatus::kBadConfig;
    return status_;
  }
  boom_ = boom;
  truck_ = truck;
  thresholds_ = thresholds;
  config_ = config;
  gravity_ground_ = truck::gravity_in_truck(truck.gravity_mps2, config.slope_roll_rad, config.slope_pitch_rad);
  fastest_rate_ = detail::fastest_truck_rate(truck);
  if (config.substeps > 0) {
    substeps_ = config.substeps;
  } else {
    const double needed = std::ceil(config.control_period_s * fastest_rate_ / kMaxStepTimesRate);
    substeps_ = static_cast<int>(std::min(std::max(needed, 1.0), static_cast<double>(kMaxSubsteps)));
  }
  rebind();
  configured_ = true;
  status_ = PlantStatus::kOk;
  return status_;
}

template <int N>
void BoomTruckPlant<N>::reset(const VecN<double, N>& q0) {
  ready_ = false;
  if (!configured_) {
    status_ = PlantStatus::kBadConfig;
    return;
  }
  if (!q0.allFinite()) {
    ++counters_.rejected_inputs;
    status_ = PlantStatus::kNonFinite;
    return;
  }
  rebind();
  y_.setZero();
  for (int j = 0; j < N; ++j) {
    const std::size_t sj = static_cast<std::size_t>(j);
    const double q = std::min(std::max(q0[j], boom_.q_min[sj]), boom_.q_max[sj]);
    y_[Layout::kQ + j] = q;
    stops_[sj] = q >= boom_.q_max[sj] ? std::int8_t{1} : (q <= boom_.q_min[sj] ? std::int8_t{-1} : std::int8_t{0});
  }
  // Static equilibrium: the held boom's generalised forces depend on the attitude
  // (its gravity turns with the body), so iterate the core's quasi-static solve.
  // The map contracts by about (boom weight x lever) / (roll or pitch stiffness) ~ 1e-2.
  const VecN<double, N> q = y_.template segment<N>(Layout::kQ);
  truck::TruckState<double> ts{};
  bool found = false;
  for (int it = 0; it < 100; ++it) {
    const Vec3<double> Q = dyn_.static_generalised_forces(q, ts.roll_rad, ts.pitch_rad);
    truck::TruckInputs<double> in = dyn_.truck_inputs();
    in.cg_wrench.force_N = Vec3<double>(0, 0, Q.x());
    in.cg_wrench.moment_Nm = Vec3<double>(Q.y(), Q.z(), 0);
    truck::QuasiStatic<double> qs;
    if (truck::quasi_static(truck_, in, qs) != truck::QuasiStaticStatus::kOk) break;
    const double change = std::fabs(qs.state.heave_m - ts.heave_m) +
                          std::fabs(qs.state.roll_rad - ts.roll_rad) +
                          std::fabs(qs.state.pitch_rad - ts.pitch_rad);
    ts = qs.state;
    if (change <= 1e-15) {
      found = true;
      break;
    }
  }
  set_truck_state<N>(y_, ts);
  effort_.setZero();
  mode_ = ActuatorMode::kDisabled;
  locked_ = true;
  hold_.fill(true);
  period_index_ = 0;
  h_dp_ = 0;
  refresh_sample();
  ready_ = true;
  status_ = found ? PlantStatus::kOk : PlantStatus::kTruckOutOfRange;
}

template <int N>
void BoomTruckPlant<N>::set_state(const State& y) {
  if (!configured_ || !y.allFinite()) {
    status_ = configured_ ? PlantStatus::kNonFinite : PlantStatus::kBadConfig;
    return;
  }
  rebind();
  y_ = y;
  for (int j = 0; j < N; ++j) {
    const std::size_t sj = static_cast<std::size_t>(j);
    double& qj = y_[Layout::kQ + j];
    qj = std::min(std::max(qj, boom_.q_min[sj]), boom_.q_max[sj]);
    stops_[sj] = qj >= boom_.q_max[sj] ? std::int8_t{1} : (qj <= boom_.q_min[sj] ? std::int8_t{-1} : std::int8_t{0});
    // A joint on a stop cannot move into it.
    double& vj = y_[Layout::kQd + j];
    if ((stops_[sj] > 0 && vj > 0) || (stops_[sj] < 0 && vj < 0)) vj = 0;
  }
  h_dp_ = 0;
  refresh_sample();
  ready_ = true;
  status_ = PlantStatus::kOk;
}

template <int N>
bool BoomTruckPlant<N>::derivative(const State& y, State& dy) {
  dyn_.assemble(y, effort_);
  dyn_.solve(effort_, hold_, stops_, result_);
  if (!result_.solved) return false;
  dy.template segment<N>(Layout::kQ) = y.template segment<N>(Layout::kQd);
  dy.template segment<N>(Layout::kQd) = result_.qdd;
  dy.template segment<7>(Layout::kTruck) = y.template segment<7>(Layout::kTruckRate);
  dy.template segment<3>(Layout::kTruckRate) = result_.body_accel;
  for (int i = 0; i < 4; ++i) {
    dy[Layout::kTruckRate + 3 + i] = result_.wheel_accel_mps2[static_cast<std::size_t>(i)];
  }
  return true;
}

template <int N>
bool BoomTruckPlant<N>::rk4_step(double h) {
  State& k1 = k_[0];
  State& k2 = k_[1];
  State& k3 = k_[2];
  State& k4 = k_[3];
  State& tmp = k_[4];
  if (!derivative(y_, k1)) return false;
  tmp = y_ + (0.5 * h) * k1;
  if (!derivative(tmp, k2)) return false;
  tmp = y_ + (0.5 * h) * k2;
  if (!derivative(tmp, k3)) return false;
  tmp = y_ + h * k3;
  if (!derivative(tmp, k4)) return false;
  y_ += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  return true;
}

template <int N>
double BoomTruckPlant<N>::dp_error(const State& y, const State& y_new, double h) const {
  using namespace dopri;
  double err = 0;
  for (int i = 0; i < Layout::kSize; ++i) {
    const double e = h * (e1 * k_[0][i] + e3 * k_[2][i] + e4 * k_[3][i] + e5 * k_[4][i] +
                          e6 * k_[5][i] + e7 * k_[6][i]);
    const double scale = std::max(config_.atol, config_.rtol * std::max(std::fabs(y[i]), std::fabs(y_new[i])));
    err = std::max(err, std::fabs(e) / scale);
  }
  return err;  // <= 1 passes (ode45: err <= rtol in its own scaling)
}

template <int N>
PlantStatus BoomTruckPlant<N>::dp_period() {
  using namespace dopri;
  const double T = config_.control_period_s;
  if (!derivative(y_, k_[0])) return PlantStatus::kNonFinite;
  if (!(h_dp_ > 0)) {
    // ode45's first step: 0.8 rtol^(1/5) over the largest relative rate.
    double rh = 0;
    for (int i = 0; i < Layout::kSize; ++i) {
      rh = std::max(rh, std::fabs(k_[0][i]) / std::max(std::fabs(y_[i]), config_.atol / config_.rtol));
    }
    rh /= 0.8 * std::pow(config_.rtol, 0.2);
    h_dp_ = T;
    if (h_dp_ * rh > 1.0) h_dp_ = 1.0 / rh;
  }
  double t = 0;
  State y_new;
  State stage;
  for (long steps = 0; t < T; ++steps) {
    if (steps >= kMaxDpStepsPerPeriod) return PlantStatus::kStepSizeUnderflow;
    const double remaining = T - t;
    const bool last = h_dp_ * 1.1 >= remaining;
    double h = last ? remaining : h_dp_;
    const double h_min = 16.0 * 2.220446049250313e-16 * (static_cast<double>(period_index_) * T + t + T);
    bool failed = false;
    for (;;) {
      if (h < h_min) return PlantStatus::kStepSizeUnderflow;
      stage = y_ + h * (a21 * k_[0]);
      if (!derivative(stage, k_[1])) return PlantStatus::kNonFinite;
      stage = y_ + h * (a31 * k_[0] + a32 * k_[1]);
      if (!derivative(stage, k_[2])) return PlantStatus::kNonFinite;
      stage = y_ + h * (a41 * k_[0] + a42 * k_[1] + a43 * k_[2]);
      if (!derivative(stage, k_[3])) return PlantStatus::kNonFinite;
      stage = y_ + h * (a51 * k_[0] + a52 * k_[1] + a53 * k_[2] + a54 * k_[3]);
      if (!derivative(stage, k_[4])) return PlantStatus::kNonFinite;
      stage = y_ + h * (a61 * k_[0] + a62 * k_[1] + a63 * k_[2] + a64 * k_[3] + a65 * k_[4]);
      if (!derivative(stage, k_[5])) return PlantStatus::kNonFinite;
      y_new = y_ + h * (b1 * k_[0] + b3 * k_[2] + b4 * k_[3] + b5 * k_[4] + b6 * k_[5]);
      if (!y_new.allFinite() || !derivative(y_new, k_[6])) return PlantStatus::kNonFinite;
      const double err = dp_error(y_, y_new, h);
      if (err <= 1.0) {
        ++counters_.dp_accepted;
        // ode45's growth: 1.25 err^(1/5), at most 5x, and none right after a rejection.
        if (!failed) {
          const double shrink = 1.25 * std::pow(err, 0.2);
          const double next = shrink > 0.2 ? h / shrink : 5.0 * h;
          // A step shortened to land on the period's end keeps the longer proposal.
          h_dp_ = last ? std::max(h_dp_, next) : next;
        }
        break;
      }
      ++counters_.dp_rejected;
      h = failed ? 0.5 * h : h * std::max(0.1, 0.8 * std::pow(err, -0.2));
      h_dp_ = h;
      failed = true;
    }
    y_ = y_new;
    t = (h >= remaining) ? T : t + h;
    k_[0] = k_[6];  // first same as last
    if (enforce_stops() && t < T) {
      if (!derivative(y_, k_[0])) return PlantStatus::kNonFinite;
    }
  }
  h_dp_ = std::min(h_dp_, T);
  return PlantStatus::kOk;
}

template <int N>
bool BoomTruckPlant<N>::enforce_stops() {
  Flags hit{};
  bool any_hit = false;
  bool changed = false;
  for (int j = 0; j < N; ++j) {
    const std::size_t sj = static_cast<std::size_t>(j);
    if (hold_[sj]) continue;  // valves closed: the joint does not move
    double& q = y_[Layout::kQ + j];
    const double v = y_[Layout::kQd + j];
    if (q >= boom_.q_max[sj]) {
      changed = changed || q > boom_.q_max[sj];
      q = boom_.q_max[sj];
      if (v > 0) {
        hit[sj] = true;
        any_hit = true;
      }
      stops_[sj] = 1;
    } else if (q <= boom_.q_min[sj]) {
      changed = changed || q < boom_.q_min[sj];
      q = boom_.q_min[sj];
      if (v < 0) {
        hit[sj] = true;
        any_hit = true;
      }
      stops_[sj] = -1;
    } else {
      stops_[sj] = 0;
    }
  }
  if (any_hit) {
    Flags stop{};
    for (std::size_t j = 0; j < static_cast<std::size_t>(N); ++j) {
      stop[j] = hit[j] || hold_[j] || (stops_[j] != 0 && y_[Layout::kQd + static_cast<int>(j)] == 0.0);
      if (hit[j]) ++counters_.joint_limit_hits;
    }
    dyn_.assemble(y_, effort_);
    dyn_.impact(y_, stop);
  }
  return changed || any_hit;
}

template <int N>
PlantStatus BoomTruckPlant<N>::advance(const VecN<double, N>& effort, ActuatorMode mode) {
  if (!ready_) {
    status_ = PlantStatus::kBadConfig;
    return status_;
  }
  const bool mode_known = static_cast<std::uint8_t>(mode) <= static_cast<std::uint8_t>(ActuatorMode::kHold);
  if (!mode_known || (mode == ActuatorMode::kEffort && !effort.allFinite())) {
    ++counters_.rejected_inputs;
    status_ = PlantStatus::kNonFinite;
    return status_;
  }
  rebind();
  const State before = y_;
  const StopFlags<N> stops_before = stops_;
  const bool locked = mode != ActuatorMode::kEffort;
  mode_ = mode;
  if (locked) {
    effort_.setZero();  // valves closed: commanded efforts do nothing
    hold_.fill(true);
    if (!locked_) {
      ++counters_.lock_events;
      Flags all;
      all.fill(true);
      dyn_.assemble(y_, effort_);
      dyn_.impact(y_, all);
    }
  } else {
    effort_ = effort;
    hold_.fill(false);
  }
  locked_ = locked;

  PlantStatus st = PlantStatus::kOk;
  if (config_.integrator == Integrator::kFixedStep) {
    const double h = config_.control_period_s / substeps_;
    for (int k = 0; k < substeps_ && st == PlantStatus::kOk; ++k) {
      if (!rk4_step(h)) {
        st = PlantStatus::kNonFinite;
        break;
      }
      ++counters_.substeps;
      enforce_stops();
    }
  } else {
    st = dp_period();
  }
  if (st == PlantStatus::kOk && !y_.allFinite()) st = PlantStatus::kNonFinite;
  if (st != PlantStatus::kOk) {
    if (st == PlantStatus::kNonFinite) ++counters_.non_finite_states;
    y_ = before;
    stops_ = stops_before;
    h_dp_ = 0;
    refresh_sample();
    status_ = st;
    return status_;
  }
  ++counters_.periods;
  ++period_index_;
  refresh_sample();
  const truck::TruckState<double>& ts = sample_.truck;
  if (std::fabs(ts.roll_rad) > truck::kSmallAngleLimit_rad<double> ||
      std::fabs(ts.pitch_rad) > truck::kSmallAngleLimit_rad<double>) {
    ++counters_.out_of_range_periods;
    st = PlantStatus::kTruckOutOfRange;
  }
  status_ = st;
  return status_;
}

template <int N>
void BoomTruckPlant<N>::refresh_sample() {
  dyn_.assemble(y_, effort_);
  dyn_.solve(effort_, hold_, stops_, result_);
  PlantSample<N>& s = sample_;
  s.t_s = static_cast<double>(period_index_) * config_.control_period_s;
  s.q = y_.template segment<N>(Layout::kQ);
  s.qd = y_.template segment<N>(Layout::kQd);
  s.qdd = result_.qdd;
  s.effort_applied = result_.joint_force;
  s.mode = mode_;
  s.mount_wrench = result_.mount_wrench;
  s.cg_wrench = boomrt::cg_wrench(boom_, s.mount_wrench);
  s.truck = truck_state_of<N>(y_);
  s.wheel_loads = result_.wheel_loads;
  s.stability = truck::evaluate_stability(truck_, s.wheel_loads, s.cg_wrench, gravity_ground_, thresholds_);
  s.cop_margin_m = truck::applied_cop_margin(truck_, s.cg_wrench, gravity_ground_);
}

template <int N>
double BoomTruckPlant<N>::total_energy_J() const {
  if (!ready_) return 0;
  rebind();
  const truck::TruckState<double> ts = truck_state_of<N>(y_);
  return truck::truck_energy(truck_, ts, dyn_.truck_inputs()) + dyn_.boom_energy_J(y_);
}

extern template class BoomTruckPlant<4>;
extern template class BoomTruckPlant<5>;

}  // namespace boomrt::sim
