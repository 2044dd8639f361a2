#pragma once
// Everything about the truck in one include: parameters, the 7-DOF ride model and
// its integrator, quasi-static wheel loads, stability measures.
#include "boomrt/dynamics/boom.hpp"  // the shipped scalars
#include "boomrt/truck/assessment.hpp"
#include "boomrt/truck/body_forces.hpp"
#include "boomrt/truck/build_truck.hpp"
#include "boomrt/truck/corner.hpp"
#include "boomrt/truck/dynamics.hpp"
#include "boomrt/truck/model.hpp"
#include "boomrt/truck/params.hpp"
#include "boomrt/truck/quasi_static.hpp"
#include "boomrt/truck/stability.hpp"
#include "boomrt/truck/state.hpp"

namespace boomrt {
namespace truck {

// The truck algorithms in double and float (for single-precision microcontrollers).
// src/truck defines them (EXTERN empty); every other user sees them declared extern and
// links that code, so the no-heap symbol check on the core archive reads what runs.
#define BOOMRT_TRUCK_INSTANTIATIONS(EXTERN, S)                                                       \
  EXTERN template TruckError check_truck<S>(const TruckParams<S>&, TruckField*);                     \
  EXTERN template TruckParams<S> default_truck<S>();                                                 \
  EXTERN template BuildStatus build_truck<S>(const TruckParams<S>&, TruckModel<S>&, TruckField*);    \
  EXTERN template QuasiStaticStatus quasi_static<S>(const TruckModel<S>&, const TruckInputs<S>&,     \
                                                    QuasiStatic<S>&);                                \
  EXTERN template StepStatus truck_step<S, 1>(const TruckModel<S>&, TruckData<S>&,                   \
                                              const TruckInputs<S>&, S);                             \
  EXTERN template WheelLoads<S> wheel_loads<S>(const TruckModel<S>&, const TruckState<S>&,           \
                                               const TruckInputs<S>&);                               \
  EXTERN template S truck_energy<S>(const TruckModel<S>&, const TruckState<S>&,                      \
                                    const TruckInputs<S>&);                                          \
  EXTERN template Stability<S> evaluate_stability<S>(const TruckModel<S>&, const WheelLoads<S>&,     \
                                                     const Wrench<S>&, const Vec3<S>&,               \
                                                     const StabilityThresholds<S>&);                 \
  EXTERN template bool applied_centre_of_pressure<S>(const TruckModel<S>&, const Wrench<S>&,         \
                                                     const Vec3<S>&, S&, S&, S&);                    \
  EXTERN template TruckAssessment<S> assess_truck<S>(const TruckModel<S>&, const TruckInputs<S>&,    \
                                                     const StabilityThresholds<S>&);                 \
  EXTERN template TruckAssessment<S> assess_truck<S>(const TruckModel<S>&, const Wrench<S>&, S, S,   \
                                                     const StabilityThresholds<S>&);                 \
  EXTERN template StabilityCheck<S> check_stability_cases<S>(const TruckModel<S>&, const Wrench<S>*, \
                                                             const Vec3<S>*, std::size_t,            \
                                                             const StabilityThresholds<S>&);         \
  EXTERN template TruckError check_thresholds<S>(const StabilityThresholds<S>&, ThresholdField*);    \
  EXTERN template Vec3<S> gravity_in_truck<S>(S, S, S);                                              \
  EXTERN template Vec3<S> gravity_on_slope<S>(S, S, S);

#define BOOMRT_SHIPPED_TRUCKS(EXTERN) BOOMRT_FOR_EACH_SHIPPED_SCALAR(BOOMRT_TRUCK_INSTANTIATIONS, EXTERN)

BOOMRT_SHIPPED_TRUCKS(extern)

}  // namespace truck
}  // namespace boomrt
