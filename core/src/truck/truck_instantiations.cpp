// Explicit instantiations of the truck algorithms in double and float (for
// single-precision microcontrollers). They put the code in the core library's
// object files, where the no-heap symbol check reads it.
#include "boomrt/truck/truck.hpp"

namespace boomrt {
namespace truck {

#define BOOMRT_INSTANTIATE_TRUCK(S)                                                           \
  template TruckError check_truck<S>(const TruckParams<S>&, TruckField*);                    \
  template TruckParams<S> default_truck<S>();                                                \
  template BuildStatus build_truck<S>(const TruckParams<S>&, TruckModel<S>&, TruckField*);   \
  template QuasiStaticStatus quasi_static<S>(const TruckModel<S>&, const TruckInputs<S>&,    \
                                             QuasiStatic<S>&);                               \
  template StepStatus truck_step<S, 1>(const TruckModel<S>&, TruckData<S>&,                  \
                                       const TruckInputs<S>&, S);                            \
  template WheelLoads<S> wheel_loads<S>(const TruckModel<S>&, const TruckState<S>&,          \
                                        const TruckInputs<S>&);                              \
  template S truck_energy<S>(const TruckModel<S>&, const TruckState<S>&,                     \
                             const TruckInputs<S>&);                                         \
  template Stability<S> evaluate_stability<S>(const TruckModel<S>&, const WheelLoads<S>&,    \
                                              const Wrench<S>&, const Vec3<S>&,              \
                                              const StabilityThresholds<S>&);                \
  template bool applied_centre_of_pressure<S>(const TruckModel<S>&, const Wrench<S>&,        \
                                              const Vec3<S>&, S&, S&, S&);                   \
  template TruckAssessment<S> assess_truck<S>(const TruckModel<S>&, const TruckInputs<S>&,   \
                                              const StabilityThresholds<S>&);                \
  template TruckAssessment<S> assess_truck<S>(const TruckModel<S>&, const Wrench<S>&, S, S,  \
                                              const StabilityThresholds<S>&);                \
  template StabilityCheck<S> check_stability_cases<S>(const TruckModel<S>&, const Wrench<S>*, \
                                                      const Vec3<S>*, std::size_t,           \
                                                      const StabilityThresholds<S>&);        \
  template TruckError check_thresholds<S>(const StabilityThresholds<S>&, ThresholdField*);   \
  template Vec3<S> gravity_in_truck<S>(S, S, S);                                             \
  template Vec3<S> gravity_on_slope<S>(S, S, S);

BOOMRT_INSTANTIATE_TRUCK(double)
BOOMRT_INSTANTIATE_TRUCK(float)

#undef BOOMRT_INSTANTIATE_TRUCK

}  // namespace truck
}  // namespace boomrt
