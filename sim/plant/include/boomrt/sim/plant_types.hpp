#pragma once
// Configuration, status, counters and the per-period sample of the boom-on-truck plant.
#include <cstdint>

#include "boomrt/dynamics/types.hpp"
#include "boomrt/sim/actuator_command.hpp"
#include "boomrt/truck/stability.hpp"
#include "boomrt/truck/state.hpp"

namespace boomrt::sim {

enum class Integrator : std::uint8_t { kFixedStep, kDormandPrince45 };

struct PlantConfig {
  double control_period_s = 0.001;  // advance() covers exactly this much time
  int substeps = 0;                 // fixed-step RK4 substeps per period; 0 = chosen from the
                                    // fastest tire/suspension mode (see BoomTruckPlant::substeps())
  Integrator integrator = Integrator::kFixedStep;
  double rtol = 1e-8, atol = 1e-9;  // Dormand-Prince 5(4) with error control (ode45-like)
  double slope_roll_rad = 0, slope_pitch_rad = 0;  // ground attitude (truck on a slope)
};

enum class PlantStatus : std::uint8_t {
  kOk,
  kBadConfig,          // configure() refused, or advance()/reset() before a good configure()
  kNonFinite,          // non-finite input or state: the period was not applied
  kStepSizeUnderflow,  // Dormand-Prince could not meet the tolerance: state restored
  kTruckOutOfRange,    // |roll| or |pitch| beyond the small-angle range, or no static
                       // equilibrium at reset (the truck tips): integration goes on
};

constexpr const char* plant_status_name(PlantStatus s) {
  switch (s) {
    case PlantStatus::kOk: return "ok";
    case PlantStatus::kBadConfig: return "bad_config";
    case PlantStatus::kNonFinite: return "non_finite";
    case PlantStatus::kStepSizeUnderflow: return "step_size_underflow";
    case PlantStatus::kTruckOutOfRange: return "truck_out_of_range";
  }
  return "?";
}

// Which configure() check failed (for a message that names the field).
enum class PlantConfigField : std::uint8_t {
  kNone,
  kControlPeriod,
  kSubsteps,
  kTolerances,
  kSlope,
  kThresholds,
  kBoomModel,
  kTruckModel,
  kGravityMismatch,
};

constexpr const char* plant_config_field_name(PlantConfigField f) {
  switch (f) {
    case PlantConfigField::kNone: return "";
    case PlantConfigField::kControlPeriod: return "control_period_s (finite, > 0, <= 1 s)";
    case PlantConfigField::kSubsteps: return "substeps (0 = automatic, or 1..100000)";
    case PlantConfigField::kTolerances: return "rtol/atol (finite, > 0, rtol < 1)";
    case PlantConfigField::kSlope: return "slope_roll_rad/slope_pitch_rad (finite, |.| < 0.5 rad)";
    case PlantConfigField::kThresholds: return "stability thresholds (finite, >= 0)";
    case PlantConfigField::kBoomModel: return "boom model (masses, gravity)";
    case PlantConfigField::kTruckModel: return "truck model (masses, inertias, rates > 0, damping >= 0)";
    case PlantConfigField::kGravityMismatch: return "boom and truck gravity differ";
  }
  return "?";
}

// The state after the last advance() (or reset()).
template <int N>
struct PlantSample {
  double t_s = 0;
  VecN<double, N> q = VecN<double, N>::Zero();
  VecN<double, N> qd = VecN<double, N>::Zero();
  VecN<double, N> qdd = VecN<double, N>::Zero();
  // What acted on the joints: the commanded effort plus any stop or valve reaction
  // (in kHold/kDisabled the holding forces of the locked joints).
  VecN<double, N> effort_applied = VecN<double, N>::Zero();
  ActuatorMode mode = ActuatorMode::kDisabled;
  Wrench<double> mount_wrench{};  // boom on truck, frame 0 axes, about frame 0's origin
  Wrench<double> cg_wrench{};     // boom on truck, truck axes, about the sprung CG
  truck::TruckState<double> truck{};
  truck::WheelLoads<double> wheel_loads{};
  truck::Stability<double> stability{};  // evaluate_stability with the configured thresholds
  double cop_margin_m = 0;               // truck::applied_cop_margin
};

// Monotonic counters.
struct PlantCounters {
  std::uint64_t periods = 0;           // advance() calls that integrated
  std::uint64_t substeps = 0;          // RK4 substeps
  std::uint64_t dp_accepted = 0;       // Dormand-Prince steps accepted
  std::uint64_t dp_rejected = 0;       // and rejected by the error control
  std::uint64_t joint_limit_hits = 0;  // a free joint reached a stop moving into it
  std::uint64_t lock_events = 0;       // joints locked by kHold/kDisabled after kEffort
  std::uint64_t rejected_inputs = 0;   // non-finite efforts or an unknown mode
  std::uint64_t non_finite_states = 0; // a period produced NaN/inf (state restored)
  std::uint64_t out_of_range_periods = 0;  // periods ending with the truck out of range
};

}  // namespace boomrt::sim
