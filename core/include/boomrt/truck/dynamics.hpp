#pragma once
// The 7-DOF ride model's equations of motion and its fixed-step integrator.
//
//   spring  F_s,i = F0_i + k_s (z_u,i - z_s,i) + c_s (zd_u,i - zd_s,i),
//           z_s,i = z - x_i theta + y_i phi                     (force on the body, up)
//   tire    N_i   = N0_i + k_t (z_r,i - z_u,i) + c_t (zd_r,i - zd_u,i), floored at 0,
//           and 0 when the spring part  N0_i + k_t (z_r,i - z_u,i) <= 0 (lifted)
//   body    m_s zdd       =  sum F_s,i           + Q_z
//           I_x phidd     =  sum y_i F_s,i       + Q_roll
//           I_y thetadd   = -sum x_i F_s,i       + Q_pitch      (Q: body_forces.hpp)
//   wheel   m_u zdd_u,i   = -F_s,i + N_i + m_u g_z
//
// Contact is unilateral: a lifted tire carries nothing and its wheel hangs from the
// spring, so the remaining wheels carry the truck. Semi-implicit (symplectic) Euler:
// velocities first, then positions with the new velocities; energy stays bounded
// with an O(h) error and no secular drift when the dampers are zero.
#include <cstdint>

#include "boomrt/truck/body_forces.hpp"
#include "boomrt/truck/model.hpp"
#include "boomrt/truck/state.hpp"

namespace boomrt {
namespace truck {

enum class StepStatus : unsigned char {
  kOk,
  kRejectedInput,    // non-finite inputs or dt: state left unchanged
  kNonFiniteState,   // the step produced NaN/inf: state restored to before the step
  kOutOfRange,       // |roll| or |pitch| beyond the small-angle range: the model no
                     // longer describes the truck (it is tipping); integration goes on
};

constexpr const char* step_status_name(StepStatus s) {
  switch (s) {
    case StepStatus::kOk: return "ok";
    case StepStatus::kRejectedInput: return "rejected_input";
    case StepStatus::kNonFiniteState: return "non_finite_state";
    case StepStatus::kOutOfRange: return "out_of_range";
  }
  return "?";
}

// Monotonic counters (wrap at 2^32).
struct TruckCounters {
  std::uint32_t steps = 0;
  std::uint32_t rejected_inputs = 0;
  std::uint32_t non_finite_states = 0;
  std::uint32_t out_of_range_steps = 0;
  std::uint32_t lift_offs = 0;       // a wheel went from touching to lifted
  std::uint32_t touch_downs = 0;     // a lifted wheel touched again
};

// Per-truck mutable data: the state, the last step's loads and the counters.
template <typename S>
struct TruckData {
  TruckState<S> state{};
  WheelLoads<S> loads{};
  TruckCounters counters{};
};

// Largest roll or pitch for which the small-angle model is taken to hold [rad].
template <typename S>
constexpr S kSmallAngleLimit_rad = S(0.25);

// Spring forces on the body and tire loads at `s`.
template <typename S>
void corner_forces(const TruckModel<S>& m, const TruckState<S>& s, const TruckInputs<S>& in,
                   Corners<S>& spring_N, WheelLoads<S>& loads) {
  loads.total_N = S(0);
  for (std::size_t i = 0; i < kCorners; ++i) {
    const S zs = s.heave_m - m.x_m[i] * s.pitch_rad + m.y_m[i] * s.roll_rad;
    const S vs = s.heave_rate_mps - m.x_m[i] * s.pitch_rate_radps + m.y_m[i] * s.roll_rate_radps;
    spring_N[i] = m.spring_preload_N[i] + m.spring_rate_Npm[i] * (s.wheel_m[i] - zs) +
                  m.damping_Nspm[i] * (s.wheel_rate_mps[i] - vs);
    const S elastic_N = m.static_load_N[i] + m.tire_rate_Npm[i] * (in.road_height_m[i] - s.wheel_m[i]);
    const S tire_N = elastic_N + m.tire_damping_Nspm[i] * (in.road_rate_mps[i] - s.wheel_rate_mps[i]);
    const bool touching = elastic_N > S(0);
    loads.lifted[i] = !touching;
    loads.load_N[i] = (touching & (tire_N > S(0))) ? tire_N : S(0);  // &, not &&: no branch
    loads.total_N += loads.load_N[i];
  }
}

// Wheel loads of a state (what a step reports).
template <typename S>
WheelLoads<S> wheel_loads(const TruckModel<S>& m, const TruckState<S>& s, const TruckInputs<S>& in) {
  Corners<S> spring_N;
  WheelLoads<S> loads;
  corner_forces(m, s, in, spring_N, loads);
  return loads;
}

// Accelerations at `s`: heave, roll, pitch into body_acc; wheels into wheel_acc.
template <typename S>
void accelerations(const TruckModel<S>& m, const TruckState<S>& s, const TruckInputs<S>& in,
                   const Vec3<S>& Q, Vec3<S>& body_acc, Corners<S>& wheel_acc,
                   WheelLoads<S>& loads) {
  Corners<S> spring_N;
  corner_forces(m, s, in, spring_N, loads);
  Vec3<S> gen = Q;
  const S gz = in.gravity_mps2.z();
  for (std::size_t i = 0; i < kCorners; ++i) {
    gen(0) += spring_N[i];
    gen(1) += m.y_m[i] * spring_N[i];
    gen(2) -= m.x_m[i] * spring_N[i];
    wheel_acc[i] = (loads.load_N[i] - spring_N[i]) / m.unsprung_mass_kg[i] + gz;
  }
  body_acc = Vec3<S>(gen(0) / m.sprung_mass_kg, gen(1) / m.roll_inertia_kgm2,
                     gen(2) / m.pitch_inertia_kgm2);
}

// Advances data.state by dt_s in kSubsteps equal semi-implicit Euler substeps
// (a compile-time count, so the cost never depends on the data) and leaves the
// loads at the new state in data.loads.
template <typename S, int kSubsteps = 1>
StepStatus truck_step(const TruckModel<S>& m, TruckData<S>& data, const TruckInputs<S>& in,
                      S dt_s) {
  static_assert(kSubsteps >= 1, "at least one substep");
  ++data.counters.steps;
  if (!is_finite(in) || !(dt_s > S(0)) || !std::isfinite(dt_s)) {
    ++data.counters.rejected_inputs;
    return StepStatus::kRejectedInput;
  }
  const TruckState<S> before = data.state;
  const std::array<bool, kCorners> lifted_before = data.loads.lifted;
  const Vec3<S> Q = body_generalised_forces(m, in.cg_wrench, in.gravity_mps2);
  const S h = dt_s / S(kSubsteps);
  TruckState<S>& s = data.state;
  for (int k = 0; k < kSubsteps; ++k) {
    Vec3<S> body_acc;
    Corners<S> wheel_acc;
    accelerations(m, s, in, Q, body_acc, wheel_acc, data.loads);
    s.heave_rate_mps += h * body_acc(0);
    s.roll_rate_radps += h * body_acc(1);
    s.pitch_rate_radps += h * body_acc(2);
    s.heave_m += h * s.heave_rate_mps;
    s.roll_rad += h * s.roll_rate_radps;
    s.pitch_rad += h * s.pitch_rate_radps;
    for (std::size_t i = 0; i < kCorners; ++i) {
      s.wheel_rate_mps[i] += h * wheel_acc[i];
      s.wheel_m[i] += h * s.wheel_rate_mps[i];
    }
  }
  if (!is_finite(s)) {
    s = before;
    ++data.counters.non_finite_states;
    data.loads = wheel_loads(m, s, in);
    return StepStatus::kNonFiniteState;
  }
  data.loads = wheel_loads(m, s, in);
  for (std::size_t i = 0; i < kCorners; ++i) {
    if (data.loads.lifted[i] && !lifted_before[i]) ++data.counters.lift_offs;
    if (!data.loads.lifted[i] && lifted_before[i]) ++data.counters.touch_downs;
  }
  if (std::fabs(s.roll_rad) > kSmallAngleLimit_rad<S> ||
      std::fabs(s.pitch_rad) > kSmallAngleLimit_rad<S>) {
    ++data.counters.out_of_range_steps;
    return StepStatus::kOutOfRange;
  }
  return StepStatus::kOk;
}

// Mechanical energy of the conservative part (springs, tires, gravity and the
// constant boom wrench as potentials), zero-damper runs keep it constant. Absolute
// spring and tire compressions, so the unilateral tire stores 1/2 k_t max(0, d)^2.
template <typename S>
S truck_energy(const TruckModel<S>& m, const TruckState<S>& s, const TruckInputs<S>& in) {
  const Vec3<S> Q = body_generalised_forces(m, in.cg_wrench, in.gravity_mps2);
  S e = S(0.5) * (m.sprung_mass_kg * s.heave_rate_mps * s.heave_rate_mps +
                  m.roll_inertia_kgm2 * s.roll_rate_radps * s.roll_rate_radps +
                  m.pitch_inertia_kgm2 * s.pitch_rate_radps * s.pitch_rate_radps);
  e -= Q(0) * s.heave_m + Q(1) * s.roll_rad + Q(2) * s.pitch_rad;
  for (std::size_t i = 0; i < kCorners; ++i) {
    const S zs = s.heave_m - m.x_m[i] * s.pitch_rad + m.y_m[i] * s.roll_rad;
    const S spring_m = m.spring_preload_N[i] / m.spring_rate_Npm[i] + s.wheel_m[i] - zs;
    const S tire_m = m.static_load_N[i] / m.tire_rate_Npm[i] + in.road_height_m[i] - s.wheel_m[i];
    const S tire_pos_m = tire_m > S(0) ? tire_m : S(0);
    e += S(0.5) * m.unsprung_mass_kg[i] * s.wheel_rate_mps[i] * s.wheel_rate_mps[i];
    e += S(0.5) * m.spring_rate_Npm[i] * spring_m * spring_m;
    e += S(0.5) * m.tire_rate_Npm[i] * tire_pos_m * tire_pos_m;
    e -= m.unsprung_mass_kg[i] * in.gravity_mps2.z() * s.wheel_m[i];
  }
  return e;
}

}  // namespace truck
}  // namespace boomrt
