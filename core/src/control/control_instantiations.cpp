// Explicit instantiations of the control blocks for the joint counts and scalars
// boomrt ships (the paper's 4-joint boom, the default 5-joint boom; double and
// float), so the core archive holds their code and the no-heap symbol check reads it.
#include "boomrt/control/default_gains.hpp"
#include "boomrt/control/effort_saturation.hpp"
#include "boomrt/control/envelope_protection.hpp"
#include "boomrt/control/joint_control.hpp"
#include "boomrt/control/joint_estimator.hpp"
#include "boomrt/control/reference_generator.hpp"

namespace boomrt::control {

#define BOOMRT_INSTANTIATE_CONTROL(S, N)                                                       \
  template class JointEstimator<S, N>;                                                         \
  template class ReferenceGenerator<S, N>;                                                     \
  template class EnvelopeProtection<S, N>;                                                     \
  template EstimatorConfigError validate<S, N>(const EstimatorConfig<S, N>&);                  \
  template ReferenceConfigError validate<S, N>(const ReferenceLimits<S, N>&);                  \
  template EffortCommand<S, N> saturate_effort<S, N>(const VecN<S, N>&, const VecN<S, N>&,     \
                                                     EffortCounters&);                         \
  template VecN<S, N> pd_effort<S, N>(const PdGains<S, N>&, const VecN<S, N>&,                 \
                                      const VecN<S, N>&, const VecN<S, N>&, const VecN<S, N>&); \
  template VecN<S, N> pd_gravity_effort<S, N>(const PdGains<S, N>&, const VecN<S, N>&,         \
                                              const VecN<S, N>&, const VecN<S, N>&,            \
                                              const VecN<S, N>&, const VecN<S, N>&);           \
  template VecN<S, N> computed_torque_effort<S, N>(                                            \
      const ComputedTorqueGains<S, N>&, const Model<S, N>&, Data<S, N>&, const VecN<S, N>&,    \
      const VecN<S, N>&, const VecN<S, N>&, const VecN<S, N>&, const VecN<S, N>&,              \
      const BaseMotion<S>&);

BOOMRT_INSTANTIATE_CONTROL(double, 4)
BOOMRT_INSTANTIATE_CONTROL(double, 5)
BOOMRT_INSTANTIATE_CONTROL(float, 4)
BOOMRT_INSTANTIATE_CONTROL(float, 5)

#undef BOOMRT_INSTANTIATE_CONTROL

template QuinticExtremes<double> extremes<double>(const Quintic<double>&, double);
template QuinticExtremes<float> extremes<float>(const Quintic<float>&, float);
template EnvelopeConfigError validate<double>(const EnvelopeConfig<double>&);
template EnvelopeConfigError validate<float>(const EnvelopeConfig<float>&);
template PdGains<double, 4> paper_pd_gains<double>();
template PdGains<double, 5> default_pd_gains<double>();
template PdGains<float, 4> paper_pd_gains<float>();
template PdGains<float, 5> default_pd_gains<float>();

}  // namespace boomrt::control
